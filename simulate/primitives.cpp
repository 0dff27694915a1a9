#include "simulate/primitives.h"

#include <cmath>
#include <numbers>

#include "common/mesh/gltf_io.h"
#include "simulate/mesh_subdivision.h"

namespace wtex::sim {

Mesh make_uv_sphere(const glm::dvec3& centre, double radius, int rings, int segments) {
  Mesh m;
  const double pi = std::numbers::pi;
  for (int r = 0; r <= rings; ++r) {
    const double v = static_cast<double>(r) / rings;
    const double theta = v * pi;  // polar angle from +y
    for (int s = 0; s <= segments; ++s) {
      const double u = static_cast<double>(s) / segments;
      const double phi = u * 2 * pi;  // azimuth around y, from +z towards +x
      const glm::dvec3 n{std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
      m.positions.push_back(glm::vec3(centre + radius * n));
      m.normals.push_back(glm::vec3(n));
      m.texcoords.push_back(glm::vec2(static_cast<float>(u), static_cast<float>(v)));
    }
  }
  const uint32_t row = static_cast<uint32_t>(segments + 1);
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = static_cast<uint32_t>(r) * row + static_cast<uint32_t>(s);
      const uint32_t b = a + 1, c = a + row, d = c + 1;
      // Counter-clockwise seen from outside. The pole rows give one
      // zero-area triangle per quad; skip it.
      if (r != 0) m.indices.insert(m.indices.end(), {a, c, b});
      if (r != rings - 1) m.indices.insert(m.indices.end(), {b, c, d});
    }
  return m;
}

Mesh make_plane(const glm::dvec3& centre, const glm::dvec2& size, int segments) {
  Mesh m;
  for (int j = 0; j <= segments; ++j) {
    const double v = static_cast<double>(j) / segments;
    for (int i = 0; i <= segments; ++i) {
      const double u = static_cast<double>(i) / segments;
      m.positions.push_back(glm::vec3(centre + glm::dvec3((u - 0.5) * size.x, (0.5 - v) * size.y, 0.0)));
      m.normals.push_back(glm::vec3(0, 0, 1));
      m.texcoords.push_back(glm::vec2(static_cast<float>(u), static_cast<float>(v)));
    }
  }
  const uint32_t row = static_cast<uint32_t>(segments + 1);
  for (int j = 0; j < segments; ++j)
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = static_cast<uint32_t>(j) * row + static_cast<uint32_t>(i);
      const uint32_t b = a + 1, c = a + row, d = c + 1;
      // a is top-left (+y); counter-clockwise seen from +z.
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  return m;
}

namespace {

// The same cap as the largest sphere (2·2048·1024 triangles).
constexpr uint64_t kMaxSubdividedTriangles = uint64_t{4} << 20;

Status check_subdivided_size(const Mesh& mesh, int levels, const std::string& what) {
  uint64_t triangles = mesh.triangle_count();
  for (int i = 0; i < levels; ++i) triangles *= 4;
  if (triangles <= kMaxSubdividedTriangles) return ok_status();
  return make_error(ErrorCode::LimitExceeded, what + ": mesh.subdivide " + std::to_string(levels) + " would make " +
                                                  std::to_string(triangles) + " triangles (at most " +
                                                  std::to_string(kMaxSubdividedTriangles) + ")");
}

}  // namespace

Result<Mesh> build_scene_mesh(const MeshSpec& spec, bool load_texture) {
  Mesh mesh;
  std::string what;
  switch (spec.kind) {
    case MeshKind::Gltf: {
      GltfLoadOptions options;
      options.load_base_color = load_texture;
      auto loaded = load_gltf(spec.gltf, options);
      if (!loaded.ok()) return loaded.error();
      mesh = std::move(loaded.value());
      what = spec.gltf.string();
      WTEX_TRY(check_subdivided_size(mesh, spec.subdivide, what));
      mesh = subdivide_midpoint(mesh, spec.subdivide);
      break;
    }
    case MeshKind::Sphere:
      mesh = make_uv_sphere(spec.centre, spec.radius, spec.rings, spec.segments);
      what = "built-in sphere";
      break;
    case MeshKind::Plane:
      mesh = make_plane(spec.centre, spec.size, spec.segments);
      what = "built-in plane";
      break;
  }
  WTEX_TRY(validate_mesh(mesh, what));
  return mesh;
}

}  // namespace wtex::sim
