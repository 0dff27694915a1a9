#include "encoder/core/model_fit.h"

#include <algorithm>

#include "common/core/parallel.h"
#include "common/core/progress_bar.h"
#include "encoder/core/lambert_fit.h"
#include "encoder/core/specular_fit.h"

namespace wtex::encoder {

namespace {

uint32_t mix_hash(uint64_t a) {
  // SplitMix64 finaliser: a deterministic, well-spread subsampling key.
  a += 0x9e3779b97f4a7c15ull;
  a = (a ^ (a >> 30)) * 0xbf58476d1ce4e5b9ull;
  a = (a ^ (a >> 27)) * 0x94d049bb133111ebull;
  return static_cast<uint32_t>((a ^ (a >> 31)) >> 32);
}

struct FitData {
  std::vector<LambertAccumulator> lambert;  // faces·m·m
  SpecularProblem specular;
};

// Appends one observation's specular terms to its face's lobe problem.
void add_specular_sample(const CachedSample& c, const ObservationGeometry& geo, SpecularProblem& sp) {
  SpecularSample ss;
  ss.specular = c.specular;
  ss.first_term = static_cast<uint32_t>(sp.terms.size());
  ss.term_count = static_cast<uint32_t>(geo.specular_terms.size());
  sp.terms.insert(sp.terms.end(), geo.specular_terms.begin(), geo.specular_terms.end());
  sp.samples.push_back(ss);
}

// Concatenates the faces' lobe problems in face order, so that the fit does
// not depend on thread scheduling.
SpecularProblem concatenate(std::vector<SpecularProblem>& per_face) {
  SpecularProblem all;
  for (auto& sp : per_face) {
    const uint32_t base = static_cast<uint32_t>(all.terms.size());
    for (SpecularSample c : sp.samples) {
      c.first_term += base;
      all.samples.push_back(c);
    }
    all.terms.insert(all.terms.end(), sp.terms.begin(), sp.terms.end());
  }
  return all;
}

// Accumulates the Lambert normal equations of every texel and a
// deterministic subsample of lobe observations, from shadow-free samples.
Result<FitData> gather_fit_data(const SampledSession& s, const FitOptions& o, int threads,
                                const ProgressFn& progress) {
  FitData fit;
  const size_t faces = s.geometry.atlas.faces;
  const size_t per = s.geometry.atlas.texels_per_patch();
  fit.lambert.assign(faces * per, {});
  const SampleStore& samples = s.samples();
  const double valid = static_cast<double>(std::max<uint64_t>(1, samples.valid_samples()));
  const double keep_fraction = std::min(1.0, static_cast<double>(o.specular_samples) / valid);
  const uint32_t keep_below = static_cast<uint32_t>(keep_fraction * 4294967295.0);
  std::vector<SpecularProblem> per_face(faces);
  const bool want_specular = o.specular != SpecularModel::None;
  ProgressCounter counter(faces, [&progress](size_t d, size_t t) {
    if (progress) progress("fit samples", d, t);
  });
  WTEX_TRY(wtex::parallel_for_status(
      faces,
      [&](size_t b, size_t e) -> Status {
        ObservationGeometry geo;
        for (size_t f = b; f < e; ++f) {
          WTEX_TRY(samples.visit(f, [&](const CachedSample& c) {
            if (!c.shadow_free) return;
            const size_t gi = f * per + c.texel;
            const GridPoint& gp = s.grid.points[c.grid];
            observation_geometry(s.geometry.position[gi], s.geometry.normal[gi], s.setup.view_centres[gp.view],
                                 s.setup.lights[c.grid], nullptr, o.specular, o.fresnel_ior, geo);
            if (geo.max_cos_incidence > o.min_cos_incidence) fit.lambert[gi].add(c.diffuse, geo.diffuse_shading);
            if (!want_specular || geo.specular_terms.empty()) return;
            if (mix_hash((static_cast<uint64_t>(f) << 32) ^ (static_cast<uint64_t>(c.texel) << 20) ^ c.grid) > keep_below)
              return;
            add_specular_sample(c, geo, per_face[f]);
          }));
          counter.add();
        }
        return ok_status();
      },
      threads));
  counter.finish();
  fit.specular = concatenate(per_face);
  return fit;
}

}  // namespace

FittedModel empty_model(const SampledSession& session) {
  FittedModel m;
  m.albedo.assign(session.geometry.position.size(), glm::vec3(0.0f));
  m.lobe.model = SpecularModel::None;
  return m;
}

Result<FittedModel> fit_reflection_model(const SampledSession& in, const FitOptions& o, int threads,
                                         EncodeReport& report, const ProgressFn& progress) {
  FittedModel model;
  model.lobe.model = o.specular;
  model.lobe.eta = o.fresnel_ior;
  auto gathered = gather_fit_data(in, o, threads, progress);
  if (!gathered.ok()) return gathered.error();
  const FitData& fit = gathered.value();
  std::vector<LambertTexel> texels(in.geometry.position.size());
  std::vector<bool> usable(texels.size());
  for (size_t i = 0; i < texels.size(); ++i) {
    texels[i] = solve_lambert(fit.lambert[i]);
    usable[i] = in.geometry.usable(i);
  }
  report.albedo_texels_filled = fill_unmeasured_texels(texels, usable, in.geometry.atlas.patch_size);
  model.albedo.resize(texels.size());
  for (size_t i = 0; i < texels.size(); ++i) model.albedo[i] = texels[i].kd;
  if (model.lobe.model != SpecularModel::None) {
    SpecularFitOptions so;
    so.max_iterations = o.iterations;
    // One step: the iterations report nothing finer, but the line shows
    // that the fit runs and what it took.
    if (progress) progress("fit lobe", 0, 1);
    report.specular = fit_specular(fit.specular, so);
    if (progress) progress("fit lobe", 1, 1);
    model.lobe.ks = glm::vec3(report.specular.ks);
    model.lobe.sigma = static_cast<float>(report.specular.sigma);
    if (!report.specular.has_specular) model.lobe.model = SpecularModel::None;
  }
  return model;
}

}  // namespace wtex::encoder
