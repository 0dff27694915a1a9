#include "runtime/patch_culling.h"

#include <cmath>

namespace wtex::runtime {

namespace {
using V = std::array<double, 3>;
V sub(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V cross(const V& a, const V& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Relative margin of the back-facing test: cos(angle) below -1e-3 between the
// outward normal and the direction to the camera, far above the rounding of
// either the CPU test or the rasterizer's winding.
constexpr double kBackFacingMargin = 1e-3;
}  // namespace

PatchCulling::PatchCulling(const container::ContainerView& c) {
  const container::MeshData& mesh = c.mesh;
  const uint32_t faces = mesh.face_count();
  flipped_.assign(faces, 0);
  normal_.resize(faces);
  corner_.resize(faces);
  blocks_.resize(faces);
  auto pos = [&](uint32_t i) { return V{mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]}; };
  auto nrm = [&](uint32_t i) { return V{mesh.normals[3 * i], mesh.normals[3 * i + 1], mesh.normals[3 * i + 2]}; };
  for (uint32_t f = 0; f < faces; ++f) {
    const uint32_t i0 = mesh.indices[3 * f], i1 = mesh.indices[3 * f + 1], i2 = mesh.indices[3 * f + 2];
    V g = cross(sub(pos(i1), pos(i0)), sub(pos(i2), pos(i0)));
    const V n0 = nrm(i0), n1 = nrm(i1), n2 = nrm(i2);
    const V ns{n0[0] + n1[0] + n2[0], n0[1] + n1[1] + n2[1], n0[2] + n1[2] + n2[2]};
    if (dot(g, ns) < 0) {
      flipped_[f] = 1;
      g = {-g[0], -g[1], -g[2]};
    }
    normal_[f] = g;
    corner_[f] = pos(i0);
  }
  if (c.coefficients)
    for (size_t b = 0; b < c.coefficients->block_count(); ++b) {
      const uint32_t f = c.coefficients->block(b).face;
      if (f < faces) blocks_[f].push_back(static_cast<uint32_t>(b));
    }
}

std::vector<uint32_t> PatchCulling::visible_blocks(const std::array<double, 3>& eye) const {
  std::vector<uint32_t> out;
  for (size_t f = 0; f < normal_.size(); ++f) {
    const V to_eye = sub(eye, corner_[f]);
    const double d = dot(normal_[f], to_eye);
    // Degenerate faces (|g| = 0) and the camera in the face's plane keep
    // their patch: d = 0 is not below the negative margin.
    const double scale = std::sqrt(dot(normal_[f], normal_[f]) * dot(to_eye, to_eye));
    if (d < -kBackFacingMargin * scale) continue;
    out.insert(out.end(), blocks_[f].begin(), blocks_[f].end());
  }
  return out;
}

}  // namespace wtex::runtime
