#include "encoder/core/albedo_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>

#include "common/core/atomic_file.h"
#include "common/image/sample.h"
#include "common/session/session_io.h"
#include "common/wavelet/sparse_selection.h"
#include "encoder/core/atlas.h"
#include "encoder/core/reflection_model.h"

namespace wtex::encoder {

namespace {

struct ErrorSum {
  double err = 0;
  uint64_t values = 0;
  std::optional<double> psnr() const {
    if (values == 0) return std::nullopt;
    return wavelet::psnr_db(err, 1.0, values);
  }
};

}  // namespace

Result<AlbedoScore> score_albedo(const SampledSession& s, const std::vector<glm::vec3>& albedo,
                                 float min_cos_incidence, const std::filesystem::path& csv) {
  auto truth = load_session_albedo(s.session);
  if (!truth.ok()) return truth.error();
  const AtlasLayout& atlas = s.geometry.atlas;
  ErrorSum seen, measured, unmeasured;
  AlbedoScore out;
  std::string rows;
  if (!csv.empty())
    rows = "face,x,y,seen,lit,shadowed,min_cos_view,mean_cos_view,min_cos_light,sample_error,"
           "true_r,true_g,true_b,fit_r,fit_g,fit_b,squared_error\n";

  // Per texel of the current face.
  struct TexelStats {
    int seen = 0, lit = 0, shadowed = 0;
    float min_nv = 2, sum_nv = 0, min_nl = 2;
    double sample_err = 0;  // Σ over lit samples and channels of ((I_d − K_true·S)/S)²
    int sample_values = 0;
  };
  std::vector<TexelStats> st;
  std::vector<glm::vec3> true_albedo;
  ObservationGeometry geo;
  for (size_t f = 0; f < atlas.faces; ++f) {
    if (!s.samples().face_observed(f)) continue;
    const int m = atlas.side(f);
    const size_t per = atlas.patch_texels(f), first = atlas.first_texel(f);
    st.assign(per, TexelStats{});
    true_albedo.resize(per);
    const glm::vec2 t0 = s.mesh.texcoords[s.mesh.indices[3 * f]], t1 = s.mesh.texcoords[s.mesh.indices[3 * f + 1]],
                    t2 = s.mesh.texcoords[s.mesh.indices[3 * f + 2]];
    for (size_t t = 0; t < per; ++t) {
      const int x = static_cast<int>(t % static_cast<size_t>(m)), y = static_cast<int>(t / static_cast<size_t>(m));
      const glm::vec2 b = texel_barycentric(x, y, m);
      const glm::vec2 uv = t0 + b.x * (t1 - t0) + b.y * (t2 - t0);
      const auto rgb = sample_rgb_bilinear_repeat(truth.value(), uv.x, uv.y);
      true_albedo[t] = glm::vec3(rgb[0], rgb[1], rgb[2]);
    }
    WTEX_TRY(s.samples().visit(f, [&](const CachedSample& c) {
      TexelStats& ts = st[c.texel];
      ++ts.seen;
      if (!c.shadow_free) {
        ++ts.shadowed;
        return;
      }
      const size_t gi = first + c.texel;
      const GridPoint& gp = s.grid.points[c.grid];
      const glm::vec3 p = s.geometry.position[gi], n = s.geometry.normal[gi];
      observation_geometry(p, n, s.setup.view_centres[gp.view], s.setup.lights[c.grid], nullptr, SpecularModel::None,
                           1.5f, geo);
      if (!(geo.max_cos_incidence > min_cos_incidence)) return;
      ++ts.lit;
      // The sampler only keeps samples seen from the front, so |c − p| > 0.
      const float nv = glm::dot(n, glm::normalize(s.setup.view_centres[gp.view] - p));
      ts.min_nv = std::min(ts.min_nv, nv);
      ts.sum_nv += nv;
      ts.min_nl = std::min(ts.min_nl, geo.max_cos_incidence);
      for (int ch = 0; ch < 3; ++ch) {
        const float sh = geo.diffuse_shading[ch];
        if (!(sh > 0.0f)) continue;  // a dark light channel: no albedo to compare
        const double e = (c.diffuse[ch] - true_albedo[c.texel][ch] * sh) / sh;
        ts.sample_err += e * e;
        ++ts.sample_values;
      }
    }));
    for (size_t t = 0; t < per; ++t) {
      const TexelStats& ts = st[t];
      if (ts.seen == 0) continue;
      const glm::vec3 a = albedo[first + t];
      double e = 0;
      for (int ch = 0; ch < 3; ++ch) {
        const double d = static_cast<double>(a[ch]) - true_albedo[t][ch];
        e += d * d;
      }
      ErrorSum& group = ts.lit > 0 ? measured : unmeasured;
      group.err += e;
      group.values += 3;
      seen.err += e;
      seen.values += 3;
      ++(ts.lit > 0 ? out.measured_texels : out.unmeasured_texels);
      if (!csv.empty()) {
        char buf[320];
        const glm::vec3 tr = true_albedo[t];
        // lit > 0 for the means; sample_values > 0 for the sample error.
        std::snprintf(buf, sizeof buf, "%zu,%zu,%zu,%d,%d,%d,%.4f,%.4f,%.4f,%.6g,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.6g\n", f,
                      t % static_cast<size_t>(m), t / static_cast<size_t>(m), ts.seen, ts.lit, ts.shadowed,
                      ts.lit ? ts.min_nv : 0.0f, ts.lit ? ts.sum_nv / static_cast<float>(ts.lit) : 0.0f,
                      ts.lit ? ts.min_nl : 0.0f,
                      ts.sample_values ? std::sqrt(ts.sample_err / ts.sample_values) : 0.0, tr.r, tr.g, tr.b, a.r, a.g,
                      a.b, e);
        rows += buf;
      }
    }
  }
  out.seen_psnr_db = seen.psnr();
  out.measured_psnr_db = measured.psnr();
  out.unmeasured_psnr_db = unmeasured.psnr();
  if (!csv.empty()) WTEX_TRY(write_file_atomic(csv, rows));
  return out;
}

}  // namespace wtex::encoder
