// Surface attributes at a ray hit: interpolated position, shading normal,
// texture coordinate and tangent frame, plus the texture-space material inputs
// (albedo, roughness scale) looked up there.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "common/mesh/mesh.h"
#include "common/raycast/raycaster.h"
#include "simulate/scene.h"

namespace wtex::sim {

struct SurfacePoint {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0, 0, 1};     // interpolated vertex normal, unit
  glm::vec3 geo_normal{0, 0, 1}; // triangle normal, unit (ray offsets)
  glm::vec3 tangent{1, 0, 0};    // unit, ⟂ normal, along increasing u
  glm::vec3 bitangent{0, 1, 0};  // normal × tangent (right-handed frame)
  glm::vec2 uv{0.0f};
  glm::vec3 albedo{0.0f};        // linear reflectance
  float roughness_scale = 1.0f;
  float ks_scale = 1.0f;          // the ks map's factor (1 without one)
};

// Per-mesh tables computed once: unit triangle normals and per-triangle
// tangents from the texture-coordinate gradient.
struct SurfaceTables {
  std::vector<glm::vec3> triangle_normals;
  std::vector<glm::vec3> triangle_tangents;
};

SurfaceTables build_surface_tables(const Mesh& mesh);

// Texture-space material inputs: albedo from the mesh's base-colour texture
// (× base colour factor) or from the procedural pattern; roughness scale from
// the roughness map (1 when there is none).
glm::vec3 albedo_at(const MaterialSpec& material, const Mesh& mesh, glm::vec2 uv);
float roughness_scale_at(const MaterialSpec& material, glm::vec2 uv);
float ks_scale_at(const MaterialSpec& material, glm::vec2 uv);

SurfacePoint surface_at(const Mesh& mesh, const SurfaceTables& tables, const MaterialSpec& material,
                        const raycast::RayHit& hit, const glm::vec3& ray_origin, const glm::vec3& ray_dir);

}  // namespace wtex::sim
