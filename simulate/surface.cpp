#include "simulate/surface.h"

#include <cmath>

#include "common/image/sample.h"
#include "common/mesh/vec_math.h"
#include "simulate/patterns.h"

namespace wtex::sim {
namespace {

// Any unit vector perpendicular to n (for triangles without a usable UV
// gradient).
glm::vec3 any_perpendicular(const glm::vec3& n) {
  const glm::vec3 helper = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return safe_normalize(glm::cross(helper, n));
}

}  // namespace

SurfaceTables build_surface_tables(const Mesh& mesh) {
  SurfaceTables t;
  const size_t n = mesh.triangle_count();
  t.triangle_normals.resize(n);
  t.triangle_tangents.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t a = mesh.indices[3 * i], b = mesh.indices[3 * i + 1], c = mesh.indices[3 * i + 2];
    const glm::vec3 e1 = mesh.positions[b] - mesh.positions[a];
    const glm::vec3 e2 = mesh.positions[c] - mesh.positions[a];
    // Zero-area triangles cannot be hit; the fallback keeps the table finite.
    const glm::vec3 ng = safe_normalize(glm::cross(e1, e2), mesh.normals[a]);
    t.triangle_normals[i] = ng;
    glm::vec3 tangent = any_perpendicular(ng);
    if (mesh.has_texcoords()) {
      const glm::vec2 d1 = mesh.texcoords[b] - mesh.texcoords[a];
      const glm::vec2 d2 = mesh.texcoords[c] - mesh.texcoords[a];
      const float det = d1.x * d2.y - d2.x * d1.y;
      // Division guard: a triangle whose UVs are collinear has no u gradient.
      if (std::fabs(det) > 1e-12f) tangent = safe_normalize((e1 * d2.y - e2 * d1.y) / det, tangent);
    }
    t.triangle_tangents[i] = tangent;
  }
  return t;
}

glm::vec3 albedo_at(const MaterialSpec& material, const Mesh& mesh, glm::vec2 uv) {
  const AlbedoSpec& a = material.albedo;
  if (a.from_texture) {
    const glm::vec3 factor(mesh.base_color_factor);
    if (!mesh.base_color) return factor;  // parse/setup rejects this case; keeps it defined
    const auto rgb = sample_rgb_bilinear_repeat(*mesh.base_color, uv.x, uv.y);
    return factor * glm::vec3(rgb[0], rgb[1], rgb[2]);
  }
  const float w = pattern_weight(a.pattern, static_cast<float>(a.scale), uv.x, uv.y);
  return glm::mix(glm::vec3(a.color_a), glm::vec3(a.color_b), w);
}

namespace {

float scale_at(const std::optional<ScaleMapSpec>& map, glm::vec2 uv) {
  if (!map) return 1.0f;
  const float w = pattern_weight(map->pattern, static_cast<float>(map->scale), uv.x, uv.y);
  return static_cast<float>(map->min + (map->max - map->min) * w);
}

}  // namespace

float roughness_scale_at(const MaterialSpec& material, glm::vec2 uv) {
  return scale_at(material.specular.roughness_map, uv);
}

float ks_scale_at(const MaterialSpec& material, glm::vec2 uv) { return scale_at(material.specular.ks_map, uv); }

SurfacePoint surface_at(const Mesh& mesh, const SurfaceTables& tables, const MaterialSpec& material,
                        const raycast::RayHit& hit, const glm::vec3& ray_origin, const glm::vec3& ray_dir) {
  SurfacePoint s;
  const size_t tri = hit.triangle;
  const uint32_t a = mesh.indices[3 * tri], b = mesh.indices[3 * tri + 1], c = mesh.indices[3 * tri + 2];
  const float w0 = 1.0f - hit.b1 - hit.b2;
  s.position = ray_origin + hit.t * ray_dir;
  s.geo_normal = tables.triangle_normals[tri];
  s.normal = safe_normalize(w0 * mesh.normals[a] + hit.b1 * mesh.normals[b] + hit.b2 * mesh.normals[c], s.geo_normal);
  if (mesh.has_texcoords()) s.uv = w0 * mesh.texcoords[a] + hit.b1 * mesh.texcoords[b] + hit.b2 * mesh.texcoords[c];
  // Gram–Schmidt the triangle tangent against the shading normal.
  const glm::vec3 t = tables.triangle_tangents[tri];
  s.tangent = safe_normalize(t - s.normal * glm::dot(s.normal, t), any_perpendicular(s.normal));
  s.bitangent = glm::cross(s.normal, s.tangent);
  s.albedo = albedo_at(material, mesh, s.uv);
  s.roughness_scale = roughness_scale_at(material, s.uv);
  s.ks_scale = ks_scale_at(material, s.uv);
  return s;
}

}  // namespace wtex::sim
