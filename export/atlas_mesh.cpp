// The container's mesh as glTF wants it: one vertex per face corner with the
// corner's atlas coordinates (docs/export.md, "Texture coordinates").
#include <glm/geometric.hpp>

#include "common/mesh/mesh.h"
#include "export/export_model.h"

namespace wtex::exporter {

namespace {

glm::vec3 vec3_at(const std::vector<float>& v, uint32_t i) { return {v[3 * i], v[3 * i + 1], v[3 * i + 2]}; }

// The container's normals, or area-weighted ones where it stores none.
std::vector<glm::vec3> vertex_normals(const container::MeshData& m) {
  std::vector<glm::vec3> positions(m.vertex_count);
  for (uint32_t i = 0; i < m.vertex_count; ++i) positions[i] = vec3_at(m.positions, i);
  if (m.normals.empty()) return compute_area_weighted_normals(positions, m.indices);
  std::vector<glm::vec3> normals(m.vertex_count);
  // The reader refuses zero normals, so the length is > 0.
  for (uint32_t i = 0; i < m.vertex_count; ++i) normals[i] = glm::normalize(vec3_at(m.normals, i));
  return normals;
}

}  // namespace

// Corner 0 of face f maps to its patch origin, corner 1 to +x, corner 2 to +y
// (docs/container.md, "atlas"). The corners go to the centres of the
// patch's corner texels, not to its outer edge: a viewer's bilinear filter
// then never reaches into the neighbouring face's patch, as the runtime's
// clamped lookup never does.
Result<ExportMesh> atlas_mesh(const container::ContainerView& c, const std::string& what) {
  const container::MeshData& m = c.mesh;
  const container::AtlasLayout& a = c.atlas;
  if (a.face_count() != m.face_count())
    return make_error(ErrorCode::InvalidData, what + ": atlas and mesh face counts differ");
  const std::vector<glm::vec3> normals = vertex_normals(m);
  // The reader checks width, height >= patch size >= 2, so the divisions are by >= 2.
  const float inv_w = 1.0f / static_cast<float>(a.width), inv_h = 1.0f / static_cast<float>(a.height);
  const float far = static_cast<float>(a.patch_size) - 0.5f;
  const glm::vec2 corner_offsets[3] = {{0.5f, 0.5f}, {far, 0.5f}, {0.5f, far}};
  ExportMesh out;
  for (uint32_t f = 0; f < m.face_count(); ++f) {
    const glm::vec2 origin(static_cast<float>(a.origins[f].x), static_cast<float>(a.origins[f].y));
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = m.indices[3 * f + k];
      out.positions.push_back(vec3_at(m.positions, v));
      out.normals.push_back(normals[v]);
      const glm::vec2 texel = origin + corner_offsets[k];
      out.uvs.push_back({texel.x * inv_w, texel.y * inv_h});
      out.indices.push_back(static_cast<uint32_t>(out.indices.size()));
    }
  }
  return out;
}

}  // namespace wtex::exporter
