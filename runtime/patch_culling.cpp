#include "runtime/patch_culling.h"

#include <algorithm>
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

// Centroid and the largest distance from it to a corner, in float (16 bytes
// a face) with the radius rounded up past the float rounding of the centre.
std::array<float, 4> bounding_sphere(const V& a, const V& b, const V& c) {
  const V m{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
  double r = 0;
  for (const V& p : {a, b, c}) r = std::max(r, std::sqrt(dot(sub(p, m), sub(p, m))));  // dot >= 0
  const double extent = std::abs(m[0]) + std::abs(m[1]) + std::abs(m[2]);
  return {float(m[0]), float(m[1]), float(m[2]), float(r * (1 + 1e-5) + extent * 1e-6)};
}

// The frustum's half-spaces in camera coordinates (OpenCV: x right, y down,
// z forward): n·q >= 0 inside, n of unit length, and the near plane
// z >= near. The image border u = 0 is fx x + cx z = 0, u = width is
// fx x + (cx - width) z = 0 (u = fx x / z + cx), the same for v.
struct Frustum {
  std::array<V, 4> sides;
  double near_plane = 0;
};

Frustum frustum_of(const ViewSetup& v) {
  const auto unit = [](V n) {
    const double l = std::sqrt(dot(n, n));  // > 0: fx, fy > 0 (setup_view)
    return V{n[0] / l, n[1] / l, n[2] / l};
  };
  const double W = v.width, H = v.height;
  return {{unit({v.fx, 0, v.cx}), unit({-v.fx, 0, W - v.cx}), unit({0, v.fy, v.cy}), unit({0, -v.fy, H - v.cy})},
          v.near_plane};
}

// Whole sphere beyond one plane (the pose is rigid, so the radius holds in
// camera space too: setup_view reads or builds rotations), by a margin relative to its distance from
// the camera (far above the rounding of the rasterizer's clipping).
bool outside(const Frustum& fr, const V& q, double r) {
  const double margin = r + 1e-3 * (std::abs(q[2]) + r) + 1e-9;
  if (q[2] < fr.near_plane - margin) return true;
  for (const V& n : fr.sides)
    if (dot(n, q) < -margin) return true;
  return false;
}
}  // namespace

PatchCulling::PatchCulling(const container::ContainerView& c) {
  const container::MeshData& mesh = c.mesh;
  const uint32_t faces = mesh.face_count();
  flipped_.assign(faces, 0);
  normal_.resize(faces);
  corner_.resize(faces);
  blocks_.resize(faces);
  bounds_.resize(faces);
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
    bounds_[f] = bounding_sphere(pos(i0), pos(i1), pos(i2));
  }
  if (c.coefficients)
    for (size_t b = 0; b < c.coefficients->block_count(); ++b) {
      const uint32_t f = c.coefficients->block(b).face;
      if (f < faces) blocks_[f].push_back(static_cast<uint32_t>(b));
    }
}

bool PatchCulling::front_facing(size_t f, const V& eye) const {
  const V to_eye = sub(eye, corner_[f]);
  const double d = dot(normal_[f], to_eye);
  // Degenerate faces (|g| = 0) and the camera in the face's plane keep
  // their patch: d = 0 is not below the negative margin.
  const double scale = std::sqrt(dot(normal_[f], normal_[f]) * dot(to_eye, to_eye));
  return !(d < -kBackFacingMargin * scale);
}

std::vector<uint32_t> PatchCulling::visible_blocks(const V& eye) const {
  std::vector<uint32_t> out;
  for (size_t f = 0; f < normal_.size(); ++f)
    if (front_facing(f, eye)) out.insert(out.end(), blocks_[f].begin(), blocks_[f].end());
  return out;
}

std::vector<uint32_t> PatchCulling::visible_blocks(const ViewSetup& view, bool frustum) const {
  if (!frustum) return visible_blocks(view.camera_position);
  const Frustum fr = frustum_of(view);
  std::vector<uint32_t> out;
  for (size_t f = 0; f < normal_.size(); ++f) {
    if (!front_facing(f, view.camera_position)) continue;
    const std::array<float, 4>& b = bounds_[f];
    if (outside(fr, to_camera(view.pose, {b[0], b[1], b[2]}), b[3])) continue;
    out.insert(out.end(), blocks_[f].begin(), blocks_[f].end());
  }
  return out;
}

}  // namespace wtex::runtime
