#include "encoder/core/texel_sampler.h"

#include <cmath>
#include <optional>

#include <glm/geometric.hpp>

#include "encoder/core/shadow_masks.h"

namespace wtex::encoder {

Status fill_sampler_views(const Session& session, const CaptureGrid& grid, SamplerSetup& setup) {
  if (!session.camera) return make_error(ErrorCode::InvalidData, "session has no camera");
  setup.intrinsics = session.camera->intrinsics;
  setup.view_poses = all_view_poses(*session.camera);
  setup.view_centres.clear();
  for (const glm::dmat4& pose : setup.view_poses) {
    // Poses are rigid (rotation + translation), so the inverse exists.
    const glm::dvec4 c = glm::inverse(pose) * glm::dvec4(0, 0, 0, 1);
    setup.view_centres.emplace_back(c);
  }
  setup.lights.assign(grid.size(), {});
  for (size_t g = 0; g < grid.size(); ++g) {
    const GridPoint& p = grid.points[g];
    if (p.view >= setup.view_poses.size())
      return make_error(ErrorCode::OutOfBounds, "grid point " + std::to_string(g) + " uses view " +
                                                    std::to_string(p.view) + " of " +
                                                    std::to_string(setup.view_poses.size()));
    for (int l : p.lights) {
      auto pos = light_position_object(session, static_cast<size_t>(l), p.view);
      if (!pos.ok()) return pos.error();
      const PointLight& pl = session.lights[static_cast<size_t>(l)];
      setup.lights[g].push_back({glm::vec3(*pos), glm::vec3(pl.intensity), pl.falloff == LightFalloff::InverseSquare});
    }
  }
  return ok_status();
}

namespace {

// Bilinear sample at continuous pixel coordinates (u, v) where pixel (x, y)
// has its centre at (x + ½, y + ½). False when the 2×2 footprint leaves the
// image.
bool sample_bilinear(const ImageF& img, double u, double v, glm::vec3& out) {
  const double fx = u - 0.5, fy = v - 0.5;
  const double x0f = std::floor(fx), y0f = std::floor(fy);
  if (!(x0f >= 0.0) || !(y0f >= 0.0) || x0f + 1 > img.width - 1 || y0f + 1 > img.height - 1) return false;
  const int x0 = static_cast<int>(x0f), y0 = static_cast<int>(y0f);
  const float ax = static_cast<float>(fx - x0f), ay = static_cast<float>(fy - y0f);
  const int ch = img.channels;
  for (int c = 0; c < 3; ++c) {
    const int cc = ch >= 3 ? c : 0;  // gray images replicate to RGB
    const float v00 = img.at(x0, y0, cc), v10 = img.at(x0 + 1, y0, cc);
    const float v01 = img.at(x0, y0 + 1, cc), v11 = img.at(x0 + 1, y0 + 1, cc);
    out[c] = (1 - ay) * ((1 - ax) * v00 + ax * v10) + ay * ((1 - ax) * v01 + ax * v11);
  }
  return true;
}

// True when the four pixels of the bilinear footprint at (u, v) all see the
// texel's own surface: a depth within tol of z (no silhouette, no nearer
// occluder) on a triangle facing the same way as the texel's (cos > 0.5, so
// a fold of the object that happens to lie at a similar depth is rejected).
bool footprint_sees_surface(const DepthMap& d, const std::vector<glm::vec3>& face_normals, double u, double v,
                            float z, float tol, const glm::vec3& fn) {
  const int x0 = static_cast<int>(std::floor(u - 0.5)), y0 = static_cast<int>(std::floor(v - 0.5));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= d.width || y0 + 1 >= d.height) return false;
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const size_t i = d.index(x0 + dx, y0 + dy);
      if (!(std::fabs(d.z[i] - z) <= tol)) return false;  // +inf background fails too
      if (d.face[i] >= face_normals.size() || !(glm::dot(face_normals[d.face[i]], fn) > 0.5f)) return false;
    }
  return true;
}

// True when the four pixels of the bilinear footprint at (u, v) are all lit
// (footprint_sees_surface has already checked they are inside the image).
bool footprint_lit(const ShadowMasks& lit, size_t g, double u, double v) {
  const int x0 = static_cast<int>(std::floor(u - 0.5)), y0 = static_cast<int>(std::floor(v - 0.5));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= lit.width || y0 + 1 >= lit.height) return false;
  const std::vector<uint8_t>& m = lit.lit[g];
  const size_t w = static_cast<size_t>(lit.width);
  const size_t i = static_cast<size_t>(y0) * w + static_cast<size_t>(x0);
  return m[i] && m[i + 1] && m[i + w] && m[i + w + 1];
}

// Where texel (p, n) of a face with normal fn lands in grid point gp's view,
// or nothing when that view cannot measure it: facing away, behind the
// camera, or hidden or at a silhouette by the depth test (`depth_edge`
// counts those).
std::optional<glm::dvec2> visible_pixel(const SamplerSetup& s, const GridPoint& gp, const glm::vec3& p,
                                        const glm::vec3& n, const glm::vec3& fn, uint64_t& depth_edge) {
  const glm::vec3 to_cam = s.view_centres[gp.view] - p;
  const float dist = glm::length(to_cam);
  if (!(dist > s.ray_offset)) return std::nullopt;  // camera at the surface: no view direction
  const glm::vec3 v = to_cam / dist;
  // Both normals must face the camera: the geometric one decides what is
  // physically visible, the interpolated one what the model shades.
  if (!(glm::dot(fn, v) > 0.0f) || !(glm::dot(n, v) > s.min_cos_view)) return std::nullopt;
  const glm::dvec4 pc = s.view_poses[gp.view] * glm::dvec4(glm::dvec3(p), 1.0);
  if (!(pc.z > 1e-9)) return std::nullopt;  // behind the camera: no projection
  const glm::dvec2 px(s.intrinsics.fx * pc.x / pc.z + s.intrinsics.cx, s.intrinsics.fy * pc.y / pc.z + s.intrinsics.cy);
  if (s.depth) {
    // One pixel spans z/fx object units; a surface slanted by θ_r changes
    // depth by up to that over tan θ_r, hence the 1/cos θ_r (floored so
    // grazing samples still get a finite tolerance).
    const float cos_r = std::max(glm::dot(fn, v), 0.05f);
    const float tol = s.depth_tolerance_px * static_cast<float>(pc.z / s.intrinsics.fx) / cos_r;
    if (!footprint_sees_surface((*s.depth)[gp.view], s.geometry->face_normal, px.x, px.y, static_cast<float>(pc.z), tol,
                                fn)) {
      ++depth_edge;
      return std::nullopt;
    }
  }
  return px;
}

enum class PolarizerRead { Ok, Outside, Saturated };

// Every polarizer image of grid point gp, bilinear at px.
PolarizerRead read_polarizers(const SamplerSetup& s, const GridPoint& gp, const glm::dvec2& px,
                              std::vector<glm::vec3>& pol_rgb) {
  pol_rgb.resize(gp.images.size());
  bool inside = true, sat = false;
  for (size_t k = 0; k < gp.images.size() && inside; ++k) {
    inside = sample_bilinear((*s.images)[gp.images[k]], px.x, px.y, pol_rgb[k]);
    for (int ch = 0; ch < 3 && inside; ++ch) {
      if (!std::isfinite(pol_rgb[k][ch])) inside = false;
      if (pol_rgb[k][ch] >= gp.saturation) sat = true;
    }
  }
  if (!inside) return PolarizerRead::Outside;
  return sat ? PolarizerRead::Saturated : PolarizerRead::Ok;
}

// Whether no light that is on is blocked at texel (p, n) of grid point g:
// from the shadow masks of the pixels it was read from, or by tracing rays.
bool shadow_free_sample(const SamplerSetup& s, size_t g, const glm::vec3& p, const glm::vec3& n, const glm::vec3& fn,
                        const glm::dvec2& px, uint64_t& shadow_rays) {
  if (s.shadow_masks && s.depth) {
    // The texel's own terminator (below), then the pixels it was read from.
    for (const LightSample& l : s.lights[g]) {
      const glm::vec3 to_l = l.position - p;
      if (!(glm::dot(fn, to_l) > 0.0f) && glm::dot(n, to_l) > 0.0f) return false;
    }
    return footprint_lit(*s.shadow_masks, g, px.x, px.y);
  }
  if (!s.occluded) return true;
  const glm::vec3 origin = p + s.ray_offset * fn;
  for (const LightSample& l : s.lights[g]) {
    const glm::vec3 to_l = l.position - p;
    const float dl = glm::length(to_l);
    if (!(dl > 2 * s.ray_offset)) continue;  // light at the surface: nothing to block
    // Light behind the face while the interpolated normal still faces it
    // (the smooth-shading terminator): the face's own surface blocks the
    // light, as it does in a real object (and in wtex-simulate, whose
    // shadow ray then leaves through the back). The sample is dark, not lit
    // at the model's N·L: shadowed.
    if (!(glm::dot(fn, to_l) > 0.0f)) {
      if (glm::dot(n, to_l) > 0.0f) return false;
      continue;  // both normals face away: the model gives no light either
    }
    ++shadow_rays;
    if (s.occluded(origin, to_l / dl, dl - 2 * s.ray_offset)) return false;
  }
  return true;
}

}  // namespace

void sample_face(const SamplerSetup& s, size_t face, bool shadow_test, FaceSamples& out, SamplerCounters& counters) {
  const TexelGeometry& geo = *s.geometry;
  const CaptureGrid& grid = *s.grid;
  const size_t texels = geo.atlas.patch_texels(face);
  const size_t first = geo.atlas.first_texel(face);
  const size_t G = grid.size();
  out.face = face;
  out.m = geo.atlas.side(face);
  out.grid = G;
  out.flags.assign(texels * G, 0);
  out.diffuse.assign(texels * G, glm::vec3(0.0f));
  out.specular.assign(texels * G, glm::vec3(0.0f));
  const glm::vec3 fn = geo.face_normal[face];
  uint64_t shadow_rays = 0, valid = 0, saturated = 0, depth_edge = 0;
  std::vector<float> pol_values;
  std::vector<glm::vec3> pol_rgb;
  for (size_t t = 0; t < texels; ++t) {
    const size_t gi = first + t;
    if (!geo.usable(gi)) continue;
    const glm::vec3 p = geo.position[gi];
    const glm::vec3 n = geo.normal[gi];
    for (size_t g = 0; g < G; ++g) {
      const GridPoint& gp = grid.points[g];
      const std::optional<glm::dvec2> px = visible_pixel(s, gp, p, n, fn, depth_edge);
      if (!px) continue;
      const PolarizerRead read = read_polarizers(s, gp, *px, pol_rgb);
      if (read == PolarizerRead::Outside) continue;
      if (read == PolarizerRead::Saturated) {
        ++saturated;
        continue;
      }
      const size_t o = out.at(t, g);
      pol_values.resize(gp.images.size());
      for (int ch = 0; ch < 3; ++ch) {
        for (size_t k = 0; k < gp.images.size(); ++k) pol_values[k] = pol_rgb[k][ch];
        const Separated sep = grid.separators[g].separate(pol_values.data());
        out.diffuse[o][ch] = sep.diffuse;
        out.specular[o][ch] = sep.specular;
      }
      const bool shadow_free = !shadow_test || shadow_free_sample(s, g, p, n, fn, *px, shadow_rays);
      out.flags[o] = kSampleValid | (shadow_free ? kSampleShadowFree : 0);
      ++valid;
    }
  }
  counters.shadow_rays += shadow_rays;
  counters.valid_samples += valid;
  counters.saturated_samples += saturated;
  counters.depth_edge_samples += depth_edge;
}

}  // namespace wtex::encoder
