#include "encoder/core/encoder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <optional>

#include "common/container/container_writer.h"
#include "common/core/atomic_file.h"
#include "common/core/parallel.h"
#include "common/session/session_io.h"
#include "encoder/baselines/baseline_encoder.h"
#include "encoder/core/coefficient_passes.h"
#include "encoder/core/compact_budget.h"
#include "encoder/core/container_assembly.h"
#include "encoder/core/lambert_fit.h"
#include "encoder/core/sample_cache.h"
#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

namespace fs = std::filesystem;

nlohmann::json EncodeReport::to_json() const {
  nlohmann::json j;
  j["method"] = method;
  j["storage"] = storage;
  nlohmann::json st = nlohmann::json::array();
  double total = 0;
  for (const auto& s : stages) {
    st.push_back({{"stage", s.stage}, {"seconds", s.seconds}});
    total += s.seconds;
  }
  j["stages"] = st;
  j["total_seconds"] = total;
  j["faces"] = faces;
  j["grid_points"] = grid_points;
  j["valid_samples"] = valid_samples;
  j["raw_bytes"] = raw_bytes;
  j["container_bytes"] = container_bytes;
  j["file_bytes"] = file_bytes;
  j["ratio"] = ratio;
  j["coefficients_kept"] = coefficients_kept;
  j["coefficients_total"] = coefficients_total;
  j["dropped_energy"] = dropped_energy;
  j["psnr_texel_db"] = std::isfinite(psnr_texel_db) ? nlohmann::json(psnr_texel_db) : nlohmann::json("inf");
  j["specular"] = {{"ks", {specular.ks.r, specular.ks.g, specular.ks.b}},
                   {"sigma", specular.sigma},
                   {"has_specular", specular.has_specular},
                   {"sigma_determined", specular.sigma_determined},
                   {"iterations", specular.iterations},
                   {"initial_rms", specular.initial_rms},
                   {"final_rms", specular.final_rms},
                   {"samples", specular.samples},
                   {"note", specular.note}};
  j["albedo_texels_filled"] = albedo_texels_filled;
  j["shadow_rays"] = shadow_rays;
  j["saturated_samples"] = saturated_samples;
  j["depth_rays"] = depth_rays;
  j["depth_edge_samples"] = depth_edge_samples;
  j["budget_iterations"] = budget_iterations;
  return j;
}

namespace {

class StageClock {
 public:
  StageClock(EncodeReport& r, std::string name) : r_(r), name_(std::move(name)), t0_(std::chrono::steady_clock::now()) {}
  ~StageClock() {
    r_.stages.push_back({name_, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count()});
  }

 private:
  EncodeReport& r_;
  std::string name_;
  std::chrono::steady_clock::time_point t0_;
};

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

// Accumulates the Lambert normal equations of every texel and a
// deterministic subsample of lobe observations, from shadow-free samples.
void gather_fit_data(const SampledSession& s, const EncodeOptions& o, FitData& fit) {
  const size_t faces = s.geometry.atlas.faces;
  const size_t per = s.geometry.atlas.texels_per_patch();
  fit.lambert.assign(faces * per, {});
  const double valid = static_cast<double>(std::max<size_t>(1, s.cache.valid_samples()));
  const double keep_fraction = std::min(1.0, static_cast<double>(o.specular_fit_samples) / valid);
  const uint32_t keep_below = static_cast<uint32_t>(keep_fraction * 4294967295.0);
  std::vector<SpecularProblem> per_face(faces);
  const bool want_specular = o.specular != SpecularModel::None;
  wtex::parallel_for(
      faces,
      [&](size_t b, size_t e) {
        ObservationGeometry geo;
        for (size_t f = b; f < e; ++f)
          for (const CachedSample& c : s.cache.faces[f]) {
            if (!c.shadow_free) continue;
            const size_t gi = f * per + c.texel;
            const GridPoint& gp = s.grid.points[c.grid];
            observation_geometry(s.geometry.position[gi], s.geometry.normal[gi], s.setup.view_centres[gp.view],
                                 s.setup.lights[c.grid], nullptr, o.specular, o.fresnel_ior, geo);
            if (geo.max_cos_incidence > o.min_cos_incidence) fit.lambert[gi].add(c.diffuse, geo.diffuse_shading);
            if (!want_specular || geo.specular_terms.empty()) continue;
            if (mix_hash((static_cast<uint64_t>(f) << 32) ^ (static_cast<uint64_t>(c.texel) << 20) ^ c.grid) > keep_below)
              continue;
            SpecularProblem& sp = per_face[f];
            SpecularSample ss;
            ss.specular = c.specular;
            ss.first_term = static_cast<uint32_t>(sp.terms.size());
            ss.term_count = static_cast<uint32_t>(geo.specular_terms.size());
            sp.terms.insert(sp.terms.end(), geo.specular_terms.begin(), geo.specular_terms.end());
            sp.samples.push_back(ss);
          }
      },
      o.threads);
  // Concatenate in face order: the fit does not depend on thread scheduling.
  for (auto& sp : per_face) {
    const uint32_t base = static_cast<uint32_t>(fit.specular.terms.size());
    for (SpecularSample c : sp.samples) {
      c.first_term += base;
      fit.specular.samples.push_back(c);
    }
    fit.specular.terms.insert(fit.specular.terms.end(), sp.terms.begin(), sp.terms.end());
  }
}

}  // namespace

// The budget values no session can make valid.
static Status check_budget(const Budget& b) {
  if (b.kind == Budget::Kind::Ratio && !(b.value > 0))
    return make_error(ErrorCode::InvalidArgument, "--ratio must be positive");
  if (b.kind == Budget::Kind::Psnr && !(b.value > 0 && b.value < 200))
    return make_error(ErrorCode::InvalidArgument, "--psnr must be between 0 and 200 dB");
  return ok_status();
}

SamplingOptions sampling_options(const EncodeOptions& o) {
  SamplingOptions so;
  so.patch_size = o.patch_size;
  so.shadow_test = o.shadow_test;
  so.min_cos_view = o.min_cos_view;
  so.depth_tolerance_px = o.depth_tolerance_px;
  so.threads = o.threads;
  so.holdout = o.holdout;
  return so;
}

Result<EncodeReport> encode_session(const fs::path& session_dir, const fs::path& output, const EncodeOptions& o,
                                    const ProgressFn& progress) {
  // What can be checked without the session, before loading it: a wrong
  // budget or output path then fails at once, not after the sampling.
  WTEX_TRY(check_budget(o.budget));
  WTEX_TRY(check_output_file(output));
  SamplingOptions so = sampling_options(o);
  // Image-based coding uses no fit, so it needs no cast-shadow rays.
  so.shadow_test = so.shadow_test && o.method != Method::ImageBased && !is_baseline_method(o.method);
  auto sampled = sample_session(session_dir, so, progress);
  if (!sampled.ok()) return sampled.error();
  // The images are not needed after sampling.
  sampled.value()->images.clear();
  sampled.value()->images.shrink_to_fit();
  return encode_sampled(*sampled.value(), output, o, progress);
}

Result<EncodeReport> encode_sampled(const SampledSession& in, const fs::path& output, const EncodeOptions& o,
                                    const ProgressFn& progress) {
  EncodeReport report;
  report.method = method_name(o.method);
  report.storage = storage_name(o.storage);
  WTEX_TRY(check_budget(o.budget));
  if (in.geometry.atlas.patch_size != o.patch_size)
    return make_error(ErrorCode::InvalidArgument, "the session was sampled with patch size " +
                                                      std::to_string(in.geometry.atlas.patch_size) + ", not " +
                                                      std::to_string(o.patch_size));
  const SampleCache& cache = in.cache;
  report.stages.push_back({"load", in.stats.load_seconds});
  report.stages.push_back({"depth maps", in.stats.depth_seconds});
  report.stages.push_back({"sample+separate", in.stats.sample_seconds});
  report.faces = in.geometry.atlas.faces;
  report.grid_points = in.grid.size();
  report.valid_samples = cache.valid_samples();
  report.raw_bytes = report.valid_samples * 3;
  report.shadow_rays = in.stats.shadow_rays;
  report.saturated_samples = in.stats.saturated_samples;
  report.depth_rays = in.stats.depth_rays;
  report.depth_edge_samples = in.stats.depth_edge_samples;
  // The baselines (eigen-texture, jpeg2000) fit no model: encoder/baselines.
  if (is_baseline_method(o.method)) return encode_baseline(in, output, o, progress, std::move(report));
  FitData fit;

  // ---- Fitting: per-texel Lambert, global lobe.
  std::vector<glm::vec3> albedo(in.geometry.position.size(), glm::vec3(0.0f));
  SpecularLobe lobe;
  lobe.model = o.method == Method::ImageBased ? SpecularModel::None : o.specular;
  lobe.eta = o.fresnel_ior;
  if (o.method != Method::ImageBased) {
    StageClock clock(report, "fit");
    gather_fit_data(in, o, fit);
    std::vector<LambertTexel> texels(albedo.size());
    std::vector<bool> usable(albedo.size());
    for (size_t i = 0; i < texels.size(); ++i) {
      texels[i] = solve_lambert(fit.lambert[i]);
      usable[i] = in.geometry.usable(i);
    }
    report.albedo_texels_filled = fill_unmeasured_texels(texels, usable, o.patch_size);
    for (size_t i = 0; i < texels.size(); ++i) albedo[i] = texels[i].kd;
    if (lobe.model != SpecularModel::None) {
      SpecularFitOptions so;
      so.max_iterations = o.fit_iterations;
      report.specular = fit_specular(fit.specular, so);
      lobe.ks = glm::vec3(report.specular.ks);
      lobe.sigma = static_cast<float>(report.specular.sigma);
      if (!report.specular.has_specular) lobe.model = SpecularModel::None;
    }
  }

  std::optional<BlockTransform> bt;
  if (o.method != Method::ModelOnly) {
    auto t = make_block_transform(o.patch_size, in.grid, o);
    if (!t.ok()) return t.error();
    bt = std::move(t.value());
  }

  // ---- Reflection parameters as stored (the residual absorbs their coding error).
  ContainerParts parts;
  std::vector<glm::vec3> fitted_albedo;  // before coding: the byte split re-codes it
  SpecularLobe fitted_lobe;
  {
    StageClock clock(report, "code parameters");
    std::vector<bool> unobserved(cache.faces.size());
    for (size_t f = 0; f < unobserved.size(); ++f) unobserved[f] = cache.faces[f].empty();
    WTEX_TRY(assemble_fixed_parts(in.session, in.grid, in.mesh, in.geometry, o, unobserved, albedo, lobe,
                                  bt ? &*bt : nullptr, parts));
    fitted_albedo = albedo;
    fitted_lobe = lobe;
    if (o.storage == Storage::Compact && o.method == Method::ModelOnly && o.budget.kind == Budget::Kind::Ratio &&
        o.albedo_step <= 0) {
      // Model only has no residual to fill the budget: the albedo step alone
      // sets the size. Bisect log2(step); the size falls as the step grows.
      const double target_bytes = static_cast<double>(report.raw_bytes) / o.budget.value;
      double lo = -14, hi = 0;  // steps 2^-14 .. 1 (albedo units)
      std::optional<ContainerParts> best;
      double best_miss = std::numeric_limits<double>::infinity();
      for (int it = 0; it < 16; ++it) {
        const double mid = it == 0 ? hi : it == 1 ? lo : 0.5 * (lo + hi);
        EncodeOptions oc = o;
        oc.albedo_step = static_cast<float>(std::exp2(mid));
        ContainerParts cand;
        WTEX_TRY(assemble_fixed_parts(in.session, in.grid, in.mesh, in.geometry, oc, unobserved, fitted_albedo,
                                      fitted_lobe, nullptr, cand));
        const double rel = static_cast<double>(cand.fixed_bytes_without_entries) / target_bytes - 1.0;  // target > 0
        ++report.budget_iterations;
        if (it == 0 && rel > 0)
          return make_error(ErrorCode::InvalidArgument,
                            "impossible budget: ratio " + std::to_string(o.budget.value) + ":1 allows " +
                                std::to_string(static_cast<uint64_t>(target_bytes)) + " bytes, but the coarsest albedo " +
                                "and the fixed sections take " + std::to_string(cand.fixed_bytes_without_entries));
        if (std::fabs(rel) < best_miss) {
          best_miss = std::fabs(rel);
          best = std::move(cand);
        }
        if (it == 1 && rel < 0) break;  // even the finest step is below the budget
        if (best_miss <= o.size_tolerance / 2) break;
        if (it >= 2) (rel > 0 ? lo : hi) = mid;
      }
      parts = std::move(*best);
    }
    albedo = parts.decoded_albedo;
    lobe = parts.decoded_lobe;
  }

  // ---- Residual, transform, global selection.
  std::optional<BuiltContainer> prebuilt;  // the compact byte split's final build, when it made one
  if (o.method != Method::ModelOnly) {
    ResidualContext rctx;
    rctx.setup = &in.setup;
    rctx.albedo = &albedo;
    rctx.lobe = lobe;
    rctx.content = o.method == Method::ImageBased ? BlockContent::Input : BlockContent::Residual;
    PassContext pctx;
    pctx.residual = &rctx;
    pctx.cache = &cache;
    pctx.transform = &*bt;
    pctx.threads = o.threads;
    pctx.progress = [&](size_t d, size_t t) {
      if (progress) progress("wavelet", d, t);
    };
    std::optional<wavelet::MagnitudeHistogram> hist;
    {
      StageClock clock(report, "residual+dwt statistics");
      auto h = histogram_pass(pctx);
      if (!h.ok()) return h.error();
      hist = std::move(h.value());
    }
    report.coefficients_total = hist->total_count();
    const bool compact = o.storage == Storage::Compact;
    const Quantization quant = compact ? Quantization::Compact : Quantization::Int32;
    const uint64_t entry_bytes = 8;  // paper: uint32 index + int32 value
    // Compact quantization step for a selection threshold: a fixed multiple,
    // so a kept coefficient never rounds to zero for factors <= 2. A zero
    // threshold (keep all) or an infinite one (keep none) gets a step that
    // only has to be positive.
    auto step_for = [&](double thr) { return thr > 0 && std::isfinite(thr) ? o.compact_step_factor * thr : 1e-7; };
    auto select = [&](const wavelet::BoundaryBin& boundary, bool error_mode) -> Result<double> {
      if (boundary.bin < 0) return boundary.keep_all ? 0.0 : std::numeric_limits<double>::infinity();
      auto bin = collect_bin_pass(pctx, boundary.bin);
      if (!bin.ok()) return bin.error();
      return error_mode ? wavelet::threshold_for_max_error(boundary, std::move(bin.value()))
                        : wavelet::threshold_for_keep_count(boundary, std::move(bin.value()));
    };
    std::optional<ApplyResult> applied;
    StageClock clock(report, "select+quantize");
    if (o.budget.kind == Budget::Kind::Psnr) {
      // The transform is orthonormal, so the dropped energy is the squared
      // error over the whole tensor; only a part of it falls on measured
      // samples (the rest lands on filled ones). Scale the budget by the
      // measured share until the PSNR over measured samples is in
      // [target, target + tolerance].
      const double target_err = wavelet::squared_error_for_psnr(o.budget.value, 1.0, report.valid_samples * 3);
      double budget = target_err;
      double lo = 0, hi = std::numeric_limits<double>::infinity();  // budgets known too small / too large
      for (int it = 0; it < 12; ++it) {
        report.budget_iterations = it + 1;
        auto thr = select(wavelet::boundary_for_max_error(*hist, budget), true);
        if (!thr.ok()) return thr.error();
        auto ap = apply_pass(pctx, thr.value(), quant, step_for(thr.value()));
        if (!ap.ok()) return ap.error();
        const double psnr = wavelet::psnr_db(ap->valid_squared_error, 1.0, ap->valid_values);
        applied = std::move(ap.value());
        // A trace of the budget search (docs/encoder.md, "Budgets").
        if (std::getenv("WTEX_DEBUG_PSNR"))
          std::fprintf(stderr, "psnr search %d: budget %.6g threshold %.6g kept %llu psnr %.3f dB dropped %.6g measured %.6g\n",
                       it, budget, thr.value(), static_cast<unsigned long long>(applied->stats.kept), psnr,
                       applied->stats.dropped_energy, applied->valid_squared_error);
        if (psnr >= o.budget.value && psnr <= o.budget.value + o.psnr_tolerance_db) break;
        // The model alone already beats the target: nothing left to drop.
        if (psnr > o.budget.value && applied->stats.kept == 0) break;
        if (psnr < o.budget.value) hi = budget; else lo = budget;
        // Share of the dropped energy that lands on measured samples.
        const double share = applied->stats.dropped_energy > 0 ? applied->valid_squared_error / applied->stats.dropped_energy : 1.0;
        // Aim at the middle of the tolerance band.
        const double aim = wavelet::squared_error_for_psnr(o.budget.value + 0.5 * o.psnr_tolerance_db, 1.0, report.valid_samples * 3);
        double next = share > 0 ? aim / share : budget * 2;  // share = 0: nothing measured was lost yet
        if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : budget * 4;
        budget = next;
      }
    } else if (compact && o.budget.kind == Budget::Kind::Ratio) {
      // Byte split: for each albedo step, the residual threshold that fills
      // the rest of raw / R (measured on the serialized file), then keep the
      // step with the best measured PSNR.
      const double target_bytes = static_cast<double>(report.raw_bytes) / o.budget.value;
      CompactFit best;
      double bytes_per_coefficient = 0;  // measured by one albedo step, seeds the next
      SizeSearchCalibration calibration;  // fast-level size search (compact_budget.h)
      auto fit_one = [&](ContainerParts cand) -> Result<CompactFit> {
        albedo = cand.decoded_albedo;  // rctx.albedo points here
        // The histogram of the first albedo step only seeds the size
        // search, which measures and corrects: no new pass per step.
        return fit_to_size(pctx, *hist, std::move(cand), target_bytes, o, step_for, report.budget_iterations,
                           &bytes_per_coefficient, &calibration);
      };
      if (o.method == Method::ImageBased) {
        auto f = fit_one(parts);
        if (!f.ok()) return f.error();
        best = std::move(f.value());
      } else {
        // PSNR over albedo steps is taken as unimodal: walk from the middle
        // candidate towards the better neighbour until it stops improving.
        const std::vector<float> steps = albedo_step_candidates(o);
        std::vector<std::optional<double>> psnr(steps.size());
        std::string why_none;
        auto try_step = [&](size_t i) -> Status {
          if (psnr[i]) return ok_status();
          EncodeOptions oc = o;
          oc.albedo_step = steps[i];
          ContainerParts cand;
          std::vector<bool> unobserved(cache.faces.size());
          for (size_t f = 0; f < unobserved.size(); ++f) unobserved[f] = cache.faces[f].empty();
          WTEX_TRY(assemble_fixed_parts(in.session, in.grid, in.mesh, in.geometry, oc, unobserved, fitted_albedo,
                                        fitted_lobe, &*bt, cand));
          if (static_cast<double>(cand.fixed_bytes_without_entries) >= target_bytes) {
            psnr[i] = -std::numeric_limits<double>::infinity();
            why_none = "the coded albedo alone takes " + std::to_string(cand.fixed_bytes_without_entries) + " bytes";
            return ok_status();
          }
          auto f = fit_one(std::move(cand));
          if (!f.ok()) {
            // A step that cannot meet the size is just not a candidate.
            if (f.error().code() != ErrorCode::LimitExceeded) return f.error();
            psnr[i] = -std::numeric_limits<double>::infinity();
            why_none = f.error().message();
            return ok_status();
          }
          psnr[i] = f->psnr_db;
          if (!best.applied || f->psnr_db > best.psnr_db) best = std::move(f.value());
          return ok_status();
        };
        size_t at = o.albedo_step > 0 ? 0 : steps.size() / 2;  // 16/255 of 1..128/255
        WTEX_TRY(try_step(at));
        for (int dir : {+1, -1}) {
          size_t i = at;
          while ((dir > 0 ? i + 1 < steps.size() : i > 0)) {
            const size_t next = dir > 0 ? i + 1 : i - 1;
            WTEX_TRY(try_step(next));
            if (!(*psnr[next] > *psnr[i])) break;
            i = next;
          }
          // Went up successfully: no need to look down.
          if (dir > 0 && at + 1 < steps.size() && *psnr[at + 1] > *psnr[at]) break;
        }
        if (!best.applied)
          return make_error(ErrorCode::InvalidArgument,
                            "impossible budget: ratio " + std::to_string(o.budget.value) + ":1 allows " +
                                std::to_string(static_cast<uint64_t>(target_bytes)) + " bytes, and no albedo step fits (" +
                                why_none + ")");
      }
      // The winner at the file's zstd level; its bytes are what gets written.
      albedo = best.parts.decoded_albedo;  // a re-search in finish_at_file_level needs the winner's residual
      auto done = finish_at_file_level(pctx, *hist, std::move(best), target_bytes, o, step_for, report.budget_iterations,
                                       calibration, prebuilt.emplace());
      if (!done.ok()) return done.error();
      best = std::move(done.value());
      parts = std::move(best.parts);
      albedo = parts.decoded_albedo;
      applied = std::move(best.applied);
    } else {
      uint64_t keep = 0;
      if (o.budget.kind == Budget::Kind::Coefficients) {
        keep = static_cast<uint64_t>(std::max(0.0, o.budget.value));
      } else {
        const double target_bytes = static_cast<double>(report.raw_bytes) / o.budget.value;
        const double fixed = static_cast<double>(parts.fixed_bytes_without_entries);
        if (target_bytes < fixed)
          return make_error(ErrorCode::InvalidArgument,
                            "impossible budget: ratio " + std::to_string(o.budget.value) + ":1 allows " +
                                std::to_string(static_cast<uint64_t>(target_bytes)) + " bytes, but the " +
                                std::string(o.method == Method::ImageBased ? "block table" : "reflection parameters and block table") +
                                " alone take " + std::to_string(static_cast<uint64_t>(fixed)) +
                                " bytes (highest reachable ratio " +
                                std::to_string(static_cast<double>(report.raw_bytes) / fixed) + ":1)");
        keep = static_cast<uint64_t>((target_bytes - fixed) / static_cast<double>(entry_bytes));
      }
      auto thr = select(wavelet::boundary_for_keep_count(*hist, keep), false);
      if (!thr.ok()) return thr.error();
      auto ap = apply_pass(pctx, thr.value(), quant, step_for(thr.value()));
      if (!ap.ok()) return ap.error();
      applied = std::move(ap.value());
      report.budget_iterations = 1;
    }
    report.coefficients_kept = applied->stats.kept;
    report.dropped_energy = applied->stats.dropped_energy;
    report.psnr_texel_db = wavelet::psnr_db(applied->valid_squared_error, 1.0, applied->valid_values);
    if (!prebuilt) WTEX_TRY(attach_coefficients(*bt, std::move(applied->blocks), parts));
  } else {
    // Model only: the error is the residual energy at the measured samples.
    StageClock clock(report, "score model");
    double err = 0;
    uint64_t n = 0;
    ResidualContext rctx;
    rctx.setup = &in.setup;
    rctx.albedo = &albedo;
    rctx.lobe = lobe;
    ObservationGeometry geo;
    for (size_t f = 0; f < cache.faces.size(); ++f)
      for (const CachedSample& s : cache.faces[f]) {
        const glm::vec3 d = s.total() - model_at(rctx, f, s, geo);
        err += glm::dot(glm::dvec3(d), glm::dvec3(d));
        n += 3;
      }
    report.psnr_texel_db = wavelet::psnr_db(err, 1.0, n);
  }

  // ---- Write.
  {
    StageClock clock(report, "write");
    if (!prebuilt) {
      auto b = build_container_bytes(parts);
      if (!b.ok()) return b.error();
      prebuilt = std::move(b.value());
    }
    const BuiltContainer* bytes = &*prebuilt;
    report.file_bytes = bytes->file.size();
    report.container_bytes = bytes->file.size() - bytes->mesh_bytes;
    report.ratio = report.container_bytes > 0 ? static_cast<double>(report.raw_bytes) / report.container_bytes : 0.0;
    WTEX_TRY(write_file_atomic(output, bytes->file.data(), bytes->file.size()));
  }
  return report;
}

}  // namespace wtex::encoder
