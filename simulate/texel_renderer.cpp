#include "simulate/texel_renderer.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "common/core/atomic_file.h"
#include "common/core/parallel.h"
#include "common/tensor/npy.h"
#include "simulate/random.h"
#include "simulate/sensor.h"
#include "simulate/shading.h"
#include "simulate/surface.h"

namespace wtex::sim {

glm::vec3 direction_from_angles(double zenith_deg, double azimuth_deg) {
  const double t = zenith_deg * std::numbers::pi / 180.0, p = azimuth_deg * std::numbers::pi / 180.0;
  return glm::vec3(static_cast<float>(std::sin(t) * std::cos(p)), static_cast<float>(std::sin(t) * std::sin(p)),
                   static_cast<float>(std::cos(t)));
}

size_t texel_progress_steps(const Scene& scene) { return scene.rig.texel.light_azimuth.values.size(); }

Status render_texel_session(const Scene& scene, SessionWriter& writer, Session& session, SimulateStats& stats,
                            int threads, uint64_t seed, Progress& progress) {
  const TexelGridSpec& g = scene.rig.texel;
  const size_t n_la = g.light_azimuth.values.size(), n_lz = g.light_zenith.values.size();
  const size_t n_va = g.view_azimuth.values.size(), n_vz = g.view_zenith.values.size();
  const size_t n_pol = scene.polarizer_deg.size();
  const size_t h = static_cast<size_t>(g.patch_height), w = static_cast<size_t>(g.patch_width);
  const size_t texels = h * w;
  const Shape shape{n_la, n_lz, n_va, n_vz, n_pol, h, w, 3};

  for (const AxisSpec* a : {&g.light_azimuth, &g.light_zenith, &g.view_azimuth, &g.view_zenith})
    session.axes.push_back(SamplingAxis{a->name, a->values, a->periodic, a->unit});
  TexelData texel;
  texel.file = kTexelTensorFile;
  texel.dtype = "<f4";
  for (size_t d : shape) texel.shape.push_back(static_cast<long long>(d));
  texel.polarizer_deg = scene.polarizer_deg;
  session.texel = texel;

  // Texture-space inputs per texel, computed once (the patch is the unit square).
  std::vector<SurfacePoint> patch(texels);
  const Mesh no_mesh;  // texel grids take procedural albedo only (parser)
  for (size_t y = 0; y < h; ++y)
    for (size_t x = 0; x < w; ++x) {
      SurfacePoint& p = patch[y * w + x];
      p.uv = glm::vec2((static_cast<float>(x) + 0.5f) / static_cast<float>(w),
                       (static_cast<float>(y) + 0.5f) / static_cast<float>(h));
      p.albedo = albedo_at(scene.material, no_mesh, p.uv);
      p.roughness_scale = roughness_scale_at(scene.material, p.uv);
      p.ks_scale = ks_scale_at(scene.material, p.uv);
    }
  std::vector<float> transmission;
  for (double deg : scene.polarizer_deg)
    transmission.push_back(static_cast<float>(specular_transmission(deg, scene.effects.extinction_ratio)));

  auto header = encode_npy_header(DType::Float32, shape, 1);
  if (!header.ok()) return header.error();
  auto path = writer.path_for(kTexelTensorFile);
  if (!path.ok()) return path.error();
  AtomicFileWriter file(path.value());
  WTEX_TRY(file.open());
  WTEX_TRY(file.write(header.value().data(), header.value().size()));

  const glm::vec3 intensity(scene.lights[0].intensity);
  const glm::vec3 ks(scene.material.specular.ks);
  const bool specular = scene.material.specular.model != SpecularModel::None;
  const size_t points_per_slice = n_lz * n_va * n_vz;
  const size_t floats_per_point = n_pol * texels * 3;
  std::vector<float> slice(points_per_slice * floats_per_point);

  for (size_t la = 0; la < n_la; ++la) {
    {
      StageTimer timer(stats, "shading");
      parallel_for(
          points_per_slice,
          [&](size_t a, size_t b) {
            uint64_t d_evals = 0, s_evals = 0;
            for (size_t k = a; k < b; ++k) {
              const size_t lz = k / (n_va * n_vz), va = (k / n_vz) % n_va, vz = k % n_vz;
              const glm::vec3 l = direction_from_angles(g.light_zenith.values[lz], g.light_azimuth.values[la]);
              const glm::vec3 v = direction_from_angles(g.view_zenith.values[vz], g.view_azimuth.values[va]);
              const glm::vec3 n(0, 0, 1);
              float* out = slice.data() + k * floats_per_point;
              for (size_t t = 0; t < texels; ++t) {
                const SurfacePoint& p = patch[t];
                const glm::vec3 d = p.albedo * intensity * diffuse_term(scene.material, n, l, v);
                ++d_evals;
                glm::vec3 s(0.0f);
                if (specular) {
                  ++s_evals;
                  s = ks * intensity * specular_term(scene.material, p, l, v);
                }
                for (size_t pol = 0; pol < n_pol; ++pol) {
                  const glm::vec3 val = 0.5f * d + transmission[pol] * s;
                  float* px = out + (pol * texels + t) * 3;
                  px[0] = val.r, px[1] = val.g, px[2] = val.b;
                }
              }
            }
            stats.diffuse_evaluations += d_evals;
            stats.specular_evaluations += s_evals;
          },
          threads);
    }
    if (scene.effects.noise) {
      StageTimer timer(stats, "effect.noise");
      const NoiseSpec& ns = *scene.effects.noise;
      const double read_var = ns.read_sigma * ns.read_sigma;
      const size_t base = la * slice.size();
      parallel_for(
          slice.size(),
          [&](size_t a, size_t b) {
            for (size_t i = a; i < b; ++i) {
              const double val = slice[i];
              // Variance >= 0: the Poisson part uses max(v, 0).
              const double sd = std::sqrt(ns.gain * std::max(val, 0.0) + read_var);
              slice[i] = static_cast<float>(val + sd * standard_normal(random_key(seed, RandomStream::Noise, 0, base + i)));
            }
          },
          threads);
    }
    {
      StageTimer timer(stats, "write");
      WTEX_TRY(file.write(slice.data(), slice.size() * sizeof(float)));
    }
    progress.advance();
  }
  {
    StageTimer timer(stats, "write");
    WTEX_TRY(file.commit());
  }
  stats.images = n_la * points_per_slice * n_pol;
  stats.pixels = stats.images * texels;
  return ok_status();
}

}  // namespace wtex::sim
