#include "runtime/cpu_reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "common/decode/block_decoder.h"
#include "common/decode/point_decoder.h"
#include "common/decode/decoded_parameters.h"
#include "common/decode/patch_lookup.h"
#include "common/decode/patch_sides.h"
#include "common/decode/point_light_shading.h"

namespace wtex::runtime {

Result<RenderMode> parse_render_mode(const std::string& name) {
  if (name == "full") return RenderMode::Full;
  if (name == "model") return RenderMode::Model;
  if (name == "residual") return RenderMode::Residual;
  if (name == "diffuse") return RenderMode::Diffuse;
  if (name == "specular") return RenderMode::Specular;
  return make_error(ErrorCode::InvalidArgument, "unknown --mode '" + name + "' (full, model, residual, diffuse, specular)");
}

Result<std::vector<float>> decode_residual_atlas_cpu(const container::ContainerView& c,
                                                     const std::vector<decode::GridWeight>& weights, double budget) {
  const uint32_t W = c.atlas.width, H = c.atlas.height;
  std::vector<float> atlas(size_t(3) * W * H, 0.0f);
  if (!c.coefficients) return atlas;
  const container::CoefficientsView& cv = *c.coefficients;
  auto section = decode::BlockDecoder::make(cv);
  if (!section) return section.error();
  // Faces of mixed sides each decode with their own side's transform.
  auto per_side = decode::PatchSideDecoders<decode::BlockDecoder>::make(*section, c.atlas);
  if (!per_side) return per_side.error();
  for (size_t b = 0; b < cv.block_count(); ++b) {
    const container::BlockInfo info = cv.block(b);
    if (info.channel >= 3 || info.face >= c.atlas.face_count()) continue;
    const decode::BlockDecoder& dec = per_side->for_face(info.face);
    const uint32_t m = c.atlas.side(info.face);
    const size_t samples = dec.original_elements() / (size_t(m) * m);  // m >= 1 (reader-checked)
    auto t = dec.decode(cv, b, budget);
    if (!t) return t.error();
    const container::PatchOrigin o = c.atlas.origins[info.face];
    for (uint32_t x = 0; x < m; ++x)
      for (uint32_t y = 0; y < m; ++y) {
        double v = 0;
        for (const decode::GridWeight& w : weights) v += w.weight * t.value()[(size_t(x) * m + y) * samples + w.flat_index];
        atlas[(size_t(info.channel) * H + (o.y + y)) * W + (o.x + x)] = static_cast<float>(v);
      }
  }
  return atlas;
}

Result<std::vector<float>> decode_residual_atlas_at_point_cpu(const container::ContainerView& c,
                                                              const std::vector<double>& positions, double budget) {
  const uint32_t W = c.atlas.width, H = c.atlas.height, M = c.atlas.patch_size;
  std::vector<float> atlas(size_t(3) * W * H, 0.0f);
  if (!c.coefficients) return atlas;
  const container::CoefficientsView& cv = *c.coefficients;
  auto section = decode::PointDecoder::make(cv);
  if (!section) return section.error();
  if (section->patch_x() != M || section->patch_y() != M)
    return make_error(ErrorCode::InvalidData, "coefficient blocks are not the atlas's " + std::to_string(M) + "x" +
                                                  std::to_string(M) + " patches");
  auto per_side = decode::PatchSideDecoders<decode::PointDecoder>::make(*section, c.atlas);
  if (!per_side) return per_side.error();
  // The rows of the sampling axes do not depend on the patch side.
  auto rows = section->rows_at(c.metadata.sampling_axes, positions);
  if (!rows) return rows.error();
  for (size_t b = 0; b < cv.block_count(); ++b) {
    const container::BlockInfo info = cv.block(b);
    if (info.channel >= 3 || info.face >= c.atlas.face_count()) continue;
    auto t = per_side->for_face(info.face).decode(cv, b, rows.value(), budget);
    if (!t) return t.error();
    const uint32_t m = c.atlas.side(info.face);
    const container::PatchOrigin o = c.atlas.origins[info.face];
    for (uint32_t x = 0; x < m; ++x)
      for (uint32_t y = 0; y < m; ++y)
        atlas[(size_t(info.channel) * H + (o.y + y)) * W + (o.x + x)] = t.value()[size_t(x) * m + y];
  }
  return atlas;
}

namespace {

glm::dvec3 vertex(const container::MeshData& mesh, uint32_t i) {
  return glm::dvec3(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
}

// Faces binned by their projected bounding box into 16x16-pixel tiles, so
// each ray tests only the faces that can cover its pixel. A face with a
// corner at or behind the near plane has no finite box: it goes in every tile.
class FaceBins {
 public:
  static constexpr uint32_t kTile = 16;
  FaceBins(const container::MeshData& mesh, const ViewSetup& view);
  const std::vector<uint32_t>& at(uint32_t px, uint32_t py) const {
    return bins_[size_t(py / kTile) * tiles_x_ + px / kTile];
  }

 private:
  uint32_t tiles_x_ = 0;
  std::vector<std::vector<uint32_t>> bins_;
};

FaceBins::FaceBins(const container::MeshData& mesh, const ViewSetup& view) {
  tiles_x_ = (view.width + kTile - 1) / kTile;
  const uint32_t tiles_y = (view.height + kTile - 1) / kTile;
  bins_.resize(size_t(tiles_x_) * tiles_y);
  for (uint32_t f = 0; f < mesh.face_count(); ++f) {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    bool everywhere = false;
    for (int k = 0; k < 3; ++k) {
      const uint32_t i = mesh.indices[3 * f + k];
      const auto q = to_camera(view.pose, {mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]});
      if (!(q[2] > view.near_plane)) {
        everywhere = true;
        break;
      }
      const double u = view.fx * q[0] / q[2] + view.cx, v = view.fy * q[1] / q[2] + view.cy;  // q.z > near > 0
      x0 = std::min(x0, u);
      x1 = std::max(x1, u);
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
    }
    if (!everywhere && (x1 < 0 || y1 < 0 || x0 > view.width || y0 > view.height)) continue;
    const uint32_t tx0 = everywhere ? 0 : uint32_t(std::max(0.0, std::floor(x0 / kTile)));
    const uint32_t ty0 = everywhere ? 0 : uint32_t(std::max(0.0, std::floor(y0 / kTile)));
    const uint32_t tx1 = everywhere ? tiles_x_ - 1 : std::min(tiles_x_ - 1, uint32_t(std::max(0.0, std::floor(x1 / kTile))));
    const uint32_t ty1 = everywhere ? tiles_y - 1 : std::min(tiles_y - 1, uint32_t(std::max(0.0, std::floor(y1 / kTile))));
    for (uint32_t ty = ty0; ty <= ty1; ++ty)
      for (uint32_t tx = tx0; tx <= tx1; ++tx) bins_[size_t(ty) * tiles_x_ + tx].push_back(f);
  }
}

// The nearest face a ray from `eye` along `dir` hits beyond the near plane,
// with the hit's barycentrics (s, t) of corners 1 and 2.
struct RayHit {
  uint32_t face = UINT32_MAX;  // none
  double s = 0, t = 0;
};

RayHit nearest_hit(const container::MeshData& mesh, const std::vector<uint32_t>& faces, const glm::dvec3& eye,
                   const glm::dvec3& dir, double near_plane) {
  RayHit hit;
  double best = std::numeric_limits<double>::infinity();
  for (uint32_t f : faces) {
    const glm::dvec3 a = vertex(mesh, mesh.indices[3 * f]), b = vertex(mesh, mesh.indices[3 * f + 1]),
                     cc = vertex(mesh, mesh.indices[3 * f + 2]);
    const glm::dvec3 e1 = b - a, e2 = cc - a, pv = glm::cross(dir, e2);
    const double det = glm::dot(e1, pv);
    if (std::abs(det) < 1e-18) continue;  // ray parallel to the face
    const double inv = 1.0 / det;         // det != 0 checked above
    const glm::dvec3 tv = eye - a;
    const double s = glm::dot(tv, pv) * inv;
    if (s < 0 || s > 1) continue;
    const glm::dvec3 qv = glm::cross(tv, e1);
    const double t = glm::dot(dir, qv) * inv;
    if (t < 0 || s + t > 1) continue;
    const double dist = glm::dot(e2, qv) * inv;
    if (dist > near_plane && dist < best) {
      best = dist;
      hit = {f, s, t};
    }
  }
  return hit;
}

// What the shading of every pixel reads, decoded once per render.
struct ShadingData {
  decode::AlbedoAtlas albedo;  // empty without a diffuse section
  decode::Lobe lobe;
  std::vector<float> residual;  // channel-major atlas layers; empty when the mode needs none
  std::vector<decode::ShadingLight> lights;
};

Result<ShadingData> shading_data(const container::ContainerView& c, const ViewSetup& view, bool need_residual,
                                 double budget) {
  ShadingData d;
  if (c.diffuse) {
    auto a = decode::decode_albedo(*c.diffuse);
    if (!a) return a.error();
    d.albedo = std::move(a.value());
  }
  if (c.specular) d.lobe = decode::decode_lobe(*c.specular);
  if (need_residual) {
    auto r = decode_residual_atlas_cpu(c, view.weights, budget);
    if (!r) return r.error();
    d.residual = std::move(r.value());
  }
  for (const FrameLight& l : view.lights)
    d.lights.push_back({glm::vec3(l.position[0], l.position[1], l.position[2]),
                        glm::vec3(float(l.intensity[0]), float(l.intensity[1]), float(l.intensity[2]))});
  return d;
}

// The colour the fragment shader computes for a ray that hit `hit`.
glm::vec3 shade_hit(const container::ContainerView& c, const ShadingData& d, const RayHit& hit, const glm::dvec3& eye,
                    RenderMode mode) {
  const container::MeshData& mesh = c.mesh;
  const uint32_t W = c.atlas.width, H = c.atlas.height, m = c.atlas.side(hit.face);
  const uint32_t i0 = mesh.indices[3 * hit.face], i1 = mesh.indices[3 * hit.face + 1], i2 = mesh.indices[3 * hit.face + 2];
  const double hs = hit.s, ht = hit.t, w0 = 1 - hs - ht;
  const glm::vec3 pos(w0 * vertex(mesh, i0) + hs * vertex(mesh, i1) + ht * vertex(mesh, i2));
  auto nrm = [&](uint32_t i) { return glm::dvec3(mesh.normals[3 * i], mesh.normals[3 * i + 1], mesh.normals[3 * i + 2]); };
  const glm::dvec3 nd = w0 * nrm(i0) + hs * nrm(i1) + ht * nrm(i2);
  const double nl = glm::length(nd);
  const glm::vec3 n = nl > 1e-20 ? glm::vec3(nd / nl) : glm::vec3(0.0f);  // zero normal: no reflection
  const float* uv = &mesh.corner_uvs[6 * hit.face];
  const double u = w0 * uv[0] + hs * uv[2] + ht * uv[4], v = w0 * uv[1] + hs * uv[3] + ht * uv[5];
  // Bilinear inside the face's patch, as wtex-eval and shade.frag
  // (common/decode/patch_lookup.h); patch coordinates = barycentrics × m.
  const container::PatchOrigin o = c.atlas.origins[hit.face];
  const decode::PatchFootprint foot = decode::patch_footprint(int(m), float(u * W - o.x), float(v * H - o.y));
  auto lookup = [&](auto&& texel) {
    return decode::patch_bilinear(foot, [&](int x, int y) { return texel(o.x + uint32_t(x), o.y + uint32_t(y)); });
  };
  glm::vec3 kd(0.0f);
  if (!d.albedo.rgb.empty())
    for (int ch = 0; ch < 3; ++ch) kd[ch] = lookup([&](uint32_t x, uint32_t y) { return d.albedo.at(x, y, uint32_t(ch)); });
  const glm::dvec3 vd = eye - glm::dvec3(pos);
  const double vl = glm::length(vd);
  const glm::vec3 V = vl > 1e-10 ? glm::vec3(vd / vl) : glm::vec3(0.0f);  // camera at the point: no direction
  const decode::PointReflection refl = decode::reflect_point_lights(pos, n, V, kd, d.lobe, d.lights);
  glm::vec3 r(0.0f);
  if (!d.residual.empty())
    for (int ch = 0; ch < 3; ++ch)
      r[ch] = lookup([&](uint32_t x, uint32_t y) { return d.residual[(size_t(ch) * H + y) * W + x]; });
  switch (mode) {
    case RenderMode::Model: return refl.diffuse + refl.specular;
    case RenderMode::Residual: return glm::vec3(0.5f) + r;
    case RenderMode::Diffuse: return refl.diffuse;
    case RenderMode::Specular: return refl.specular;
    default: return refl.diffuse + refl.specular + r;
  }
}

}  // namespace

Result<CpuRender> render_cpu_reference(const container::ContainerView& c, const ViewSetup& view, RenderMode mode,
                                       double budget) {
  const container::MeshData& mesh = c.mesh;
  if (mesh.normals.empty() || mesh.corner_uvs.empty())
    return make_error(ErrorCode::InvalidData, "the mesh has no normals or no atlas UVs");
  auto data = shading_data(c, view, mode == RenderMode::Full || mode == RenderMode::Residual, budget);
  if (!data) return data.error();
  CpuRender out{ImageF(int(view.width), int(view.height), 3), ImageF(int(view.width), int(view.height), 1)};
  const auto& P = view.pose;
  const glm::dvec3 eye(view.camera_position[0], view.camera_position[1], view.camera_position[2]);
  const FaceBins bins(mesh, view);
  for (uint32_t py = 0; py < view.height; ++py)
    for (uint32_t px = 0; px < view.width; ++px) {
      // Ray through the pixel centre (OpenCV: u = fx x/z + cx), in object space.
      const glm::dvec3 dc((px + 0.5 - view.cx) / view.fx, (py + 0.5 - view.cy) / view.fy, 1.0);  // fx, fy > 0
      const glm::dvec3 dir(P[0] * dc.x + P[4] * dc.y + P[8] * dc.z, P[1] * dc.x + P[5] * dc.y + P[9] * dc.z,
                           P[2] * dc.x + P[6] * dc.y + P[10] * dc.z);
      const RayHit hit = nearest_hit(mesh, bins.at(px, py), eye, dir, view.near_plane);
      if (hit.face == UINT32_MAX) continue;
      out.coverage.at(int(px), int(py), 0) = 1.0f;
      const glm::vec3 color = shade_hit(c, data.value(), hit, eye, mode);
      for (int ch = 0; ch < 3; ++ch) out.color.at(int(px), int(py), ch) = color[ch];
    }
  return out;
}

}  // namespace wtex::runtime
