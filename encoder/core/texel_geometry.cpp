#include "encoder/core/texel_geometry.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "common/brdf/angles.h"

namespace wtex::encoder {

namespace {
// Normalises v, or returns zero when it has no direction (zero length or not
// finite). brdf::normalize_or_zero scales by the largest component first, so
// neither tiny nor huge meshes over- or underflow |v|².
glm::vec3 normalize_or_zero(const glm::vec3& v) { return brdf::normalize_or_zero(v, 0.0f); }

// Relative thresholds (docs/stability.md). A face is degenerate (zero area)
// when |e1 × e2| <= kMinSine |e1| |e2|: the sine of its corner angle is
// within ~16 fp32 ulps of zero, so its cross product is rounding noise and
// its direction is meaningless, whatever the mesh's scale.
constexpr float kMinSine = 1e-6f;
// An interpolated normal that cancelled to below this fraction of the
// weighted vertex normals it sums (opposite normals across a crease) has a
// direction dominated by rounding (~6e-8 / 1e-4 rad at the threshold): the
// texel then uses the face normal.
constexpr float kMinNormalFraction = 1e-4f;

// Unit face normal of edges e1, e2, or zero for a degenerate face. Both
// edges are normalised first (scale-free), so the cross product can neither
// overflow (edges of 1e20) nor underflow (edges of 1e-20).
glm::vec3 face_normal_or_zero(const glm::vec3& e1, const glm::vec3& e2) {
  const glm::vec3 a = normalize_or_zero(e1), b = normalize_or_zero(e2);
  if (a == glm::vec3(0.0f) || b == glm::vec3(0.0f)) return glm::vec3(0.0f);  // a zero-length edge
  const glm::vec3 c = glm::cross(a, b);  // |c| = sin of the corner angle
  if (!(glm::length(c) > kMinSine)) return glm::vec3(0.0f);
  return normalize_or_zero(c);
}
}  // namespace

TexelGeometry compute_texel_geometry(const Mesh& mesh, const AtlasLayout& atlas) {
  TexelGeometry g;
  g.atlas = atlas;
  const size_t texels = atlas.texel_count();
  g.position.assign(texels, glm::vec3(0.0f));
  g.normal.assign(texels, glm::vec3(0.0f));
  g.flags.assign(texels, 0);
  g.face_normal.assign(atlas.faces, glm::vec3(0.0f));

  for (size_t f = 0; f < atlas.faces && f < mesh.triangle_count(); ++f) {
    const uint32_t i0 = mesh.indices[3 * f], i1 = mesh.indices[3 * f + 1], i2 = mesh.indices[3 * f + 2];
    const glm::vec3 p0 = mesh.positions[i0], e1 = mesh.positions[i1] - p0, e2 = mesh.positions[i2] - p0;
    const glm::vec3 n0 = mesh.normals[i0], n1 = mesh.normals[i1], n2 = mesh.normals[i2];
    const glm::vec3 fn = face_normal_or_zero(e1, e2);
    g.face_normal[f] = fn;
    const bool face_degenerate = fn == glm::vec3(0.0f);
    const int m = atlas.side(f);
    for (int y = 0; y < m; ++y) {
      for (int x = 0; x < m; ++x) {
        const glm::ivec2 src = mirror_texel(x, y, m);
        const glm::vec2 st = texel_barycentric(src.x, src.y, m);
        const size_t i = g.index(f, x, y);
        g.position[i] = p0 + st.x * e1 + st.y * e2;
        const float w0 = 1.0f - st.x - st.y;
        const glm::vec3 sum = w0 * n0 + st.x * n1 + st.y * n2;
        const float terms = w0 * glm::length(n0) + st.x * glm::length(n1) + st.y * glm::length(n2);
        // Interpolated normals that cancel out (relative to what they sum)
        // fall back to the face normal; the negation also catches 0 <= 0.
        glm::vec3 n = glm::length(sum) > kMinNormalFraction * terms ? normalize_or_zero(sum) : glm::vec3(0.0f);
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
