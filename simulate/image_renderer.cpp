#include "simulate/image_renderer.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "common/core/parallel.h"
#include "common/mesh/vec_math.h"
#include "simulate/random.h"
#include "simulate/shading.h"

namespace wtex::sim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Offset origin on the side of the surface that `dir` leaves through, so a
// secondary ray does not hit its own triangle.
glm::vec3 offset_origin(const SurfacePoint& s, const glm::vec3& dir, float eps) {
  const float side = glm::dot(s.geo_normal, dir) >= 0.0f ? 1.0f : -1.0f;
  return s.position + s.geo_normal * (side * eps);
}

// Cosine-weighted direction about n (Malley's method) from two uniforms.
glm::vec3 cosine_direction(const glm::vec3& n, double u1, double u2) {
  const glm::vec3 helper = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 t = safe_normalize(glm::cross(helper, n));
  const glm::vec3 b = glm::cross(n, t);
  const float r = static_cast<float>(std::sqrt(u1));  // u1 in (0,1)
  const float phi = static_cast<float>(2.0 * std::numbers::pi * u2);
  // 1 − u1 > 0, so the sqrt argument is positive.
  const float z = static_cast<float>(std::sqrt(1.0 - u1));
  return safe_normalize(t * (r * std::cos(phi)) + b * (r * std::sin(phi)) + n * z, n);
}

}  // namespace

void box_filter_radiance(ShotRadiance& r, int width, int height, int k) {
  if (k <= 1) return;
  const size_t w = static_cast<size_t>(width), h = static_cast<size_t>(height), kk = static_cast<size_t>(k);
  const size_t fine_w = w * kk;
  std::vector<glm::vec3> d(w * h), s(w * h);
  const float inv = 1.0f / static_cast<float>(kk * kk);  // k >= 2 here
  for (size_t y = 0; y < h; ++y)
    for (size_t x = 0; x < w; ++x) {
      glm::vec3 sd(0.0f), ss(0.0f);
      for (size_t sy = 0; sy < kk; ++sy)
        for (size_t sx = 0; sx < kk; ++sx) {
          const size_t i = (y * kk + sy) * fine_w + x * kk + sx;
          sd += r.diffuse[i];
          ss += r.specular[i];
        }
      d[y * w + x] = sd * inv;
      s[y * w + x] = ss * inv;
    }
  r.diffuse.swap(d);
  r.specular.swap(s);
}

ImageRenderer::ImageRenderer(const Scene& scene, const Mesh& mesh, const raycast::Raycaster& raycaster,
                             const SurfaceTables& tables, SimulateStats& stats, int threads, uint64_t seed,
                             float ray_epsilon)
    : scene_(scene), mesh_(mesh), rc_(raycaster), tables_(tables), stats_(stats), threads_(threads), seed_(seed),
      eps_(ray_epsilon) {}

void ImageRenderer::trace_primary(const glm::dmat4& object_to_camera, ViewGeometry& out) const {
  StageTimer timer(stats_, "primary");
  const int k = scene_.effects.supersampling ? scene_.effects.supersampling->per_axis : 1;
  const int w = scene_.camera.width * k, h = scene_.camera.height * k;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  out.width = w;
  out.height = h;
  out.camera_to_object = glm::inverse(object_to_camera);
  out.camera_position = glm::vec3(out.camera_to_object * glm::dvec4(0, 0, 0, 1));
  out.hit.assign(n, 0);
  out.points.resize(n);
  const glm::dmat3 rot(out.camera_to_object);
  const glm::mat3 to_object(rot);
  // fov parsed in (0.1°, 170°): tan is finite and positive. The ray grid is
  // the pixel grid refined k times, so ray (x, y) passes through pixel
  // coordinate ((x + ½)/k, (y + ½)/k): k = 1 is the pixel centre.
  const double fy = 0.5 * h / std::tan(scene_.camera.fov_y_deg * std::numbers::pi / 360.0);
  const float inv_f = static_cast<float>(1.0 / fy);
  const float cx = 0.5f * static_cast<float>(w), cy = 0.5f * static_cast<float>(h);
  const glm::vec3 origin = out.camera_position;

  parallel_for(
      static_cast<size_t>(h),
      [&](size_t y0, size_t y1) {
        uint64_t rays = 0;
        for (size_t y = y0; y < y1; ++y)
          for (int x = 0; x < w; ++x) {
            const glm::vec3 d_cam((static_cast<float>(x) + 0.5f - cx) * inv_f,
                                  (static_cast<float>(y) + 0.5f - cy) * inv_f, 1.0f);
            const glm::vec3 dir = glm::normalize(to_object * d_cam);  // |d_cam| >= 1
            const raycast::RayHit hit = rc_.intersect(origin, dir, 0.0f, kInf);
            ++rays;
            const size_t i = y * static_cast<size_t>(w) + static_cast<size_t>(x);
            if (!hit.hit) continue;
            out.hit[i] = 1;
            out.points[i] = surface_at(mesh_, tables_, scene_.material, hit, origin, dir);
          }
        stats_.primary_rays += rays;
      },
      threads_);
}

glm::vec3 ImageRenderer::light_irradiance(const ShadingLight& light, const glm::vec3& p, glm::vec3& l_dir,
                                          float& dist) const {
  const glm::vec3 to_light = light.position - p;
  dist = glm::length(to_light);
  // A light exactly on the surface has no direction; it lights nothing.
  if (!(dist > 0.0f)) {
    l_dir = glm::vec3(0.0f);
    return glm::vec3(0.0f);
  }
  l_dir = to_light / dist;
  // dist > 0 (checked above) for the inverse-square division.
  return light.inverse_square ? light.intensity / (dist * dist) : light.intensity;
}

glm::vec3 ImageRenderer::bounce_radiance(const SurfacePoint& s, const std::vector<ShadingLight>& lights, uint64_t key,
                                         uint64_t& rays, uint64_t& shadow_rays, uint64_t& diffuse_evals) const {
  const int samples = scene_.effects.interreflection->samples;
  glm::vec3 sum(0.0f);
  for (int k = 0; k < samples; ++k) {
    const uint64_t kk = mix64(key ^ static_cast<uint64_t>(k) * 0x9e3779b97f4a7c15ull);
    const glm::vec3 dir = cosine_direction(s.normal, uniform01(kk), uniform01(mix64(kk)));
    const glm::vec3 o = offset_origin(s, dir, eps_);
    const raycast::RayHit hit = rc_.intersect(o, dir, 0.0f, kInf);
    ++rays;
    if (!hit.hit) continue;
    const SurfacePoint q = surface_at(mesh_, tables_, scene_.material, hit, o, dir);
    const glm::vec3 vq = -dir;
    for (const auto& light : lights) {
      glm::vec3 lq;
      float dist;
      const glm::vec3 e = light_irradiance(light, q.position, lq, dist);
      if (!(dist > 0.0f)) continue;
      if (scene_.effects.shadows) {
        ++shadow_rays;
        if (rc_.occluded(offset_origin(q, lq, eps_), lq, 0.0f, dist - 2 * eps_)) continue;
      }
      ++diffuse_evals;
      sum += q.albedo * e * diffuse_term(scene_.material, q.normal, lq, vq);
    }
  }
  // Cosine-weighted sampling: the estimator of (ρ/π)∫L cos dω is ρ · mean(L).
  // samples >= 1 (parser), so the mean is defined.
  return s.albedo * sum / static_cast<float>(samples);
}

void ImageRenderer::render_shot(const ViewGeometry& view, const std::vector<ShadingLight>& lights, uint64_t shot_key,
                                ShotRadiance& out) const {
  const size_t n = view.points.size();
  const size_t w = static_cast<size_t>(view.width);
  const size_t rows = static_cast<size_t>(view.height);
  out.diffuse.assign(n, glm::vec3(0.0f));
  out.specular.assign(n, glm::vec3(0.0f));

  // Shadows: one visibility bit per pixel and light, only when asked for.
  std::vector<uint8_t> visible;
  if (scene_.effects.shadows) {
    StageTimer timer(stats_, "shadows");
    visible.assign(n * lights.size(), 1);
    parallel_for(
        rows,
        [&](size_t y0, size_t y1) {
          uint64_t rays = 0;
          for (size_t i = y0 * w; i < y1 * w; ++i) {
            if (!view.hit[i]) continue;
            const SurfacePoint& s = view.points[i];
            for (size_t li = 0; li < lights.size(); ++li) {
              glm::vec3 l;
              float dist;
              light_irradiance(lights[li], s.position, l, dist);
              // Facing away from the light: shading gives 0 anyway; no ray needed.
              if (!(dist > 0.0f) || glm::dot(s.normal, l) <= 0.0f) continue;
              ++rays;
              if (rc_.occluded(offset_origin(s, l, eps_), l, 0.0f, dist - 2 * eps_)) visible[i * lights.size() + li] = 0;
            }
          }
          stats_.shadow_rays += rays;
        },
        threads_);
  }

  if (scene_.effects.interreflection) {
    StageTimer timer(stats_, "interreflection");
    parallel_for(
        rows,
        [&](size_t y0, size_t y1) {
          uint64_t rays = 0, shadow_rays = 0, evals = 0;
          for (size_t i = y0 * w; i < y1 * w; ++i) {
            if (!view.hit[i]) continue;
            const uint64_t key = random_key(seed_, RandomStream::Interreflection, shot_key, i);
            out.diffuse[i] += bounce_radiance(view.points[i], lights, key, rays, shadow_rays, evals);
          }
          stats_.interreflection_rays += rays;
          stats_.shadow_rays += shadow_rays;
          stats_.diffuse_evaluations += evals;
        },
        threads_);
  }

  StageTimer timer(stats_, "shading");
  const bool specular = scene_.material.specular.model != SpecularModel::None;
  const glm::vec3 ks(scene_.material.specular.ks);
  parallel_for(
      rows,
      [&](size_t y0, size_t y1) {
        uint64_t d_evals = 0, s_evals = 0;
        for (size_t i = y0 * w; i < y1 * w; ++i) {
          if (!view.hit[i]) continue;
          const SurfacePoint& s = view.points[i];
          const glm::vec3 v = safe_normalize(view.camera_position - s.position, s.normal);
          for (size_t li = 0; li < lights.size(); ++li) {
            if (!visible.empty() && !visible[i * lights.size() + li]) continue;
            glm::vec3 l;
            float dist;
            const glm::vec3 e = light_irradiance(lights[li], s.position, l, dist);
            if (!(dist > 0.0f)) continue;
            ++d_evals;
            out.diffuse[i] += s.albedo * e * diffuse_term(scene_.material, s.normal, l, v);
            if (specular) {
              ++s_evals;
              out.specular[i] += ks * e * specular_term(scene_.material, s, l, v);
            }
          }
        }
        stats_.diffuse_evaluations += d_evals;
        stats_.specular_evaluations += s_evals;
      },
      threads_);
}

}  // namespace wtex::sim
