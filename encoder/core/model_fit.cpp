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
  std::vector<LambertTexel> texels;  // faces·m·m, solved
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

// With several processes: every process's solved texels and lobe samples,
// in face order, on every process (cluster.h), so that the fill and the lobe
// fit see what one process would.
Status gather_fit_shares(const Cluster& cluster, const FaceShare& share, const AtlasLayout& atlas, FitData& fit) {
  const std::vector<LambertTexel> mine(fit.texels.begin() + static_cast<std::ptrdiff_t>(atlas.first_texel(share.first)),
                                       fit.texels.begin() + static_cast<std::ptrdiff_t>(atlas.first_texel(share.last)));
  auto texels = allgather_values(cluster, mine, "albedo texels");
  if (!texels.ok()) return texels.error();
  if (texels->size() != fit.texels.size())
    return make_error(ErrorCode::InvalidData, "the processes' shares do not cover the texels");
  fit.texels = std::move(texels.value());
  auto samples = allgather_values(cluster, fit.specular.samples, "lobe samples");
  if (!samples.ok()) return samples.error();
  auto terms = allgather_values(cluster, fit.specular.terms, "lobe terms");
  if (!terms.ok()) return terms.error();
  const std::vector<uint64_t> mine_counts{fit.specular.samples.size(), fit.specular.terms.size()};
  auto counts = allgather_values(cluster, mine_counts, "lobe counts");
  if (!counts.ok()) return counts.error();
  // Each process numbered its terms from 0: shift them past the earlier
  // processes' terms, as concatenate() does per face.
  uint64_t base = 0;
  size_t at = 0;
  for (size_t r = 0; r + 1 < counts->size(); r += 2) {
    const uint64_t n = (*counts)[r];
    for (size_t i = at; i < at + n; ++i) (*samples)[i].first_term += static_cast<uint32_t>(base);
    base += (*counts)[r + 1];
    at += n;
  }
  fit.specular.samples = std::move(samples.value());
  fit.specular.terms = std::move(terms.value());
  return ok_status();
}

// Faces whose Lambert accumulators (56 bytes per texel) are held at a time:
// 58 MB at m = 16, instead of 3.9 GB for all texels of a 1M-face object at
// m = 8. Each texel's sums come from its own face only, in the face's fixed
// sample order, so the chunks change nothing in the result.
constexpr size_t kFitChunkFaces = 4096;

struct FitPass {
  const SampledSession& s;
  const FitOptions& o;
  uint32_t keep_below = 0;   // lobe subsample threshold on mix_hash
  std::vector<SpecularProblem>& per_face;
};

// Adds the shadow-free samples of `face` to its texels' accumulators
// (`lambert` starts at the face's first texel) and its lobe subsample.
Status gather_face(const FitPass& p, size_t f, LambertAccumulator* lambert, ObservationGeometry& geo) {
  const bool want_specular = p.o.specular != SpecularModel::None;
  return p.s.samples().visit(f, [&](const CachedSample& c) {
    if (!c.shadow_free) return;
    const size_t gi = p.s.geometry.atlas.first_texel(f) + c.texel;
    const GridPoint& gp = p.s.grid.points[c.grid];
    observation_geometry(p.s.geometry.position[gi], p.s.geometry.normal[gi], p.s.setup.view_centres[gp.view],
                         p.s.setup.lights[c.grid], nullptr, p.o.specular, p.o.fresnel_ior, geo);
    if (geo.max_cos_incidence > p.o.min_cos_incidence) lambert[c.texel].add(c.diffuse, geo.diffuse_shading);
    if (!want_specular || geo.specular_terms.empty()) return;
    if (mix_hash((static_cast<uint64_t>(f) << 32) ^ (static_cast<uint64_t>(c.texel) << 20) ^ c.grid) > p.keep_below)
      return;
    add_specular_sample(c, geo, p.per_face[f]);
  });
}

// Solves the Lambert normal equations of every texel and gathers a
// deterministic subsample of lobe observations, from shadow-free samples.
Result<FitData> gather_fit_data(const SampledSession& s, const FitOptions& o, int threads,
                                const ProgressFn& progress) {
  FitData fit;
  const AtlasLayout& atlas = s.geometry.atlas;
  const size_t faces = atlas.faces;
  fit.texels.resize(atlas.texel_count());
  // max(1, n): no division by zero for a store without valid samples.
  const double valid = static_cast<double>(std::max<uint64_t>(1, s.samples().valid_samples()));
  const double keep_fraction = std::min(1.0, static_cast<double>(o.specular_samples) / valid);
  std::vector<SpecularProblem> per_face(faces);
  const FitPass pass{s, o, static_cast<uint32_t>(keep_fraction * 4294967295.0), per_face};
  const FaceShare share = s.own_faces();
  ProgressCounter counter(share.count(), [&progress](size_t d, size_t t) {
    if (progress) progress("fit samples", d, t);
  });
  std::vector<LambertAccumulator> lambert;
  for (size_t first = share.first; first < share.last; first += kFitChunkFaces) {
    const size_t last = std::min(share.last, first + kFitChunkFaces);
    const size_t chunk_first = atlas.first_texel(first);
    lambert.assign(atlas.first_texel(last) - chunk_first, {});
    WTEX_TRY(wtex::parallel_for_status(
        last - first,
        [&](size_t b, size_t e) -> Status {
          ObservationGeometry geo;
          for (size_t f = first + b; f < first + e; ++f) {
            WTEX_TRY(gather_face(pass, f, lambert.data() + (atlas.first_texel(f) - chunk_first), geo));
            counter.add();
          }
          return ok_status();
        },
        threads));
    for (size_t i = 0; i < lambert.size(); ++i) fit.texels[chunk_first + i] = solve_lambert(lambert[i]);
  }
  counter.finish();
  fit.specular = concatenate(per_face);
  if (s.cluster) WTEX_TRY(gather_fit_shares(*s.cluster, share, atlas, fit));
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
  FitData& fit = gathered.value();
  std::vector<LambertTexel> texels = std::move(fit.texels);
  std::vector<bool> usable(texels.size());
  for (size_t i = 0; i < texels.size(); ++i) usable[i] = in.geometry.usable(i);
  report.albedo_texels_filled = fill_unmeasured_texels(texels, usable, in.geometry.atlas);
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
