#include "encoder/core/texel_geometry.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace wtex::encoder {

namespace {
// Normalises v, or returns zero when |v| is too small to give a direction
// (a zero-area face or opposite vertex normals cancelling out).
glm::vec3 normalize_or_zero(const glm::vec3& v) {
  const float len2 = glm::dot(v, v);
  if (!(len2 > 1e-24f) || !std::isfinite(len2)) return glm::vec3(0.0f);
  return v / std::sqrt(len2);  // len2 > 0 checked above
}
}  // namespace

TexelGeometry compute_texel_geometry(const Mesh& mesh, const AtlasLayout& atlas) {
  TexelGeometry g;
  g.atlas = atlas;
  const int m = atlas.patch_size;
  const size_t per = atlas.texels_per_patch();
  g.position.assign(atlas.faces * per, glm::vec3(0.0f));
  g.normal.assign(atlas.faces * per, glm::vec3(0.0f));
  g.flags.assign(atlas.faces * per, 0);
  g.face_normal.assign(atlas.faces, glm::vec3(0.0f));

  for (size_t f = 0; f < atlas.faces && f < mesh.triangle_count(); ++f) {
    const uint32_t i0 = mesh.indices[3 * f], i1 = mesh.indices[3 * f + 1], i2 = mesh.indices[3 * f + 2];
    const glm::vec3 p0 = mesh.positions[i0], e1 = mesh.positions[i1] - p0, e2 = mesh.positions[i2] - p0;
    const glm::vec3 n0 = mesh.normals[i0], n1 = mesh.normals[i1], n2 = mesh.normals[i2];
    const glm::vec3 fn = normalize_or_zero(glm::cross(e1, e2));
    g.face_normal[f] = fn;
    const bool face_degenerate = fn == glm::vec3(0.0f);
    for (int y = 0; y < m; ++y) {
      for (int x = 0; x < m; ++x) {
        const glm::ivec2 src = mirror_texel(x, y, m);
        const glm::vec2 st = texel_barycentric(src.x, src.y, m);
        const size_t i = g.index(f, x, y);
        g.position[i] = p0 + st.x * e1 + st.y * e2;
        glm::vec3 n = normalize_or_zero((1.0f - st.x - st.y) * n0 + st.x * n1 + st.y * n2);
        // Interpolated normals that cancel out fall back to the face normal.
        if (n == glm::vec3(0.0f)) n = fn;
        g.normal[i] = n;
        uint8_t fl = texel_in_triangle(x, y, m) ? kTexelUsed : 0;
        if (face_degenerate || n == glm::vec3(0.0f)) fl |= kTexelDegenerate;
        g.flags[i] = fl;
      }
    }
  }
  return g;
}

}  // namespace wtex::encoder
