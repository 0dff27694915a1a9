#include "encoder/budget/size_fit.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/container/container_reader.h"

namespace wtex::encoder {

double threshold_from_histogram(const wavelet::MagnitudeHistogram& hist, uint64_t keep) {
  const wavelet::BoundaryBin b = wavelet::boundary_for_keep_count(hist, keep);
  if (b.bin < 0) return b.keep_all ? 0.0 : std::numeric_limits<double>::infinity();
  // A bin is bits 19..30 of the float32 magnitude (MagnitudeHistogram::bin_of).
  const double lo = std::bit_cast<float>(static_cast<uint32_t>(b.bin) << 19);
  const double hi = std::bit_cast<float>(static_cast<uint32_t>(b.bin + 1) << 19);
  const uint64_t in_bin = hist.count(b.bin);
  // need <= in_bin by construction; in_bin > 0 since the bin holds the threshold.
  const double kept_share = in_bin > 0 ? static_cast<double>(b.need) / static_cast<double>(in_bin) : 1.0;
  // Geometric interpolation (magnitudes are spread roughly log-uniformly
  // inside a bin); lo = 0 only for the lowest bin, where linear is all we have.
  if (!(lo > 0) || !std::isfinite(hi)) return lo + (1.0 - kept_share) * (hi - lo);
  return lo * std::pow(hi / lo, 1.0 - kept_share);
}

double typical_bytes_per_coefficient(container::EntryEncoding encoding) {
  // Measured on fish between 20:1 and 200:1 (docs/results.md,
  // "Context-coded coefficients"): 3.5-4.2 bits each context-coded, 4.9-5.9
  // through zstd; with --texel-density auto about 5 bits context-coded.
  return encoding == container::EntryEncoding::ContextCoded ? 0.5 : 0.7;
}

namespace {

// A container build, reported as one progress step.
Result<BuiltContainer> build_shown(const ContainerParts& parts, const SizeSearch& search) {
  // The zstd level matters only to compact-zstd coefficients.
  const auto& coefficients = parts.contents.coefficients;
  const std::string stage = coefficients && coefficients->encoding == container::EntryEncoding::Compact
                                ? "container build (zstd " + std::to_string(coefficients->zstd_level) + ")"
                                : std::string("container build");
  if (search.progress) search.progress(stage, 0, 1);
  auto built = build_container_bytes(parts);
  if (search.progress) search.progress(stage, 1, 1);
  return built;
}

// Whether a section's bytes change with the zstd level: only compact-zstd
// coefficients do.
bool level_dependent(container::EntryEncoding encoding) { return encoding == container::EntryEncoding::Compact; }

// A winner whose search build is already the file's bytes. Trial builds skip
// the writer's read-back, so these bytes are read back here, whole, as the
// viewer will read them: the writer never emits what the reader refuses.
Result<CompactFit> keep_search_build(CompactFit fit, const SizeSearch& search, BuiltContainer& file) {
  auto check = container::parse_container(fit.built->file, "the encoded container");
  if (!check.ok()) return check.error();
  if (search.trace) {
    char line[96];
    std::snprintf(line, sizeof line, "size fit: search build kept as the file: bytes %llu (%+.2f%%)",
                  static_cast<unsigned long long>(fit.container_bytes),
                  (static_cast<double>(fit.container_bytes) / search.target_bytes - 1.0) * 100);  // target > 0 (caller)
    search.trace(line);
  }
  file = std::move(*fit.built);
  fit.built.reset();
  return fit;
}

// The PSNR a build at `coef_bytes` would have at the rival's container bytes
// (same fixed part as this build), along the rival's slope. −inf when the
// fixed part alone fills the rival's bytes.
double estimate_at_rival(const SizeRival& rival, double psnr, double coef_bytes, double fixed) {
  const double rival_coef_bytes = rival.container_bytes - fixed;
  if (!(rival_coef_bytes > 0) || !(coef_bytes > 0)) return -std::numeric_limits<double>::infinity();
  return psnr + rival.psnr_per_log_bytes * std::log(rival_coef_bytes / coef_bytes);  // both > 0
}

}  // namespace

Result<CompactFit> fit_to_size(const PassContext& ctx, const wavelet::MagnitudeHistogram& hist, ContainerParts parts,
                               const SizeSearch& search, int& iterations, double* bytes_per_coefficient,
                               SizeSearchCalibration* calibration, const SizeRival* rival) {
  double target_bytes = search.target_bytes;
  const double fixed = static_cast<double>(parts.fixed_bytes_without_entries);
  // With a calibration the search builds at kSearchZstdLevel and aims at the
  // file target divided by the measured level factor.
  const double file_target = target_bytes;
  // For coefficients whose bytes do not depend on the zstd level there is
  // no factor to measure.
  if (calibration && !(calibration->file_over_search > 0) && !level_dependent(parts.entry_encoding))
    calibration->file_over_search = 1.0;
  auto search_target = [&]() {
    return calibration && calibration->file_over_search > 0 ? file_target / calibration->file_over_search : file_target;
  };
  target_bytes = search_target();
  double room = target_bytes - fixed;
  if (!(room > 0))
    return make_error(ErrorCode::LimitExceeded, "the fixed parts (" + std::to_string(parts.fixed_bytes_without_entries) +
                                                    " bytes) leave no room for coefficients");
  const uint64_t total = hist.total_count();
  // A first guess of the cost per kept coefficient unless the caller
  // measured one; the loop corrects it, and a closer guess saves a pass.
  const double seed = bytes_per_coefficient && *bytes_per_coefficient > 0
                          ? *bytes_per_coefficient
                          : typical_bytes_per_coefficient(parts.entry_encoding);
  double request = std::min(room / seed, static_cast<double>(total));
  // Two latest (request, coefficient bytes) points for a log-log secant.
  double prev_request = 0, prev_bytes = 0;
  // Requests known to give too small / too large a file. Bytes are not
  // strictly monotonic in the request (the quantization step follows the
  // threshold, and zstd's gain varies), so a secant step may leave this
  // bracket; it then bisects it geometrically instead of oscillating.
  double under = 0, over = std::numeric_limits<double>::infinity();
  // The last build's (coefficient bytes, PSNR), for the PSNR slope over
  // ln(coefficient bytes) between the last two builds.
  double last_coef_bytes = 0, last_psnr = 0, psnr_slope = 0;
  CompactFit best;
  std::optional<container::CoefficientSet> best_entries;
  std::string tries;
  for (int it = 0; it < 12; ++it) {
    ++iterations;
    const double thr = threshold_from_histogram(hist, static_cast<uint64_t>(std::max(1.0, request)));
    auto ap = apply_pass(ctx, thr, Quantization::Compact, search.coding.step_for(thr));
    if (!ap.ok()) return ap.error();
    // The trial is `parts` with this build's entries (no copy of the parts:
    // their decoded albedo alone is 12 B per texel); the best build's
    // entries are moved out to `best_entries`, the fit keeps their statistics.
    ContainerParts& trial = parts;
    WTEX_TRY(attach_coefficients(ctx.transforms->section(), std::move(ap->blocks), trial));
    // Only its size counts; the winner is read back when built at the file's level.
    trial.contents.coefficients->check_by_reading = false;
    // The trial's size at the search's level; the first build of an encode
    // measures it while calibrating, and is not built a second time.
    uint64_t bytes = 0;
    std::optional<BuiltContainer> this_build;
    if (calibration && !(calibration->file_over_search > 0)) {
      // First build of the encode: measure the level factor on it.
      auto at_file = build_shown(trial, search);
      if (!at_file.ok()) return at_file.error();
      trial.contents.coefficients->zstd_level = kSearchZstdLevel;
      auto at_search = build_shown(trial, search);
      if (!at_search.ok()) return at_search.error();
      bytes = at_search->file.size() - at_search->mesh_bytes;
      // bytes > 0: the container has a header and sections.
      calibration->file_over_search = static_cast<double>(at_file->file.size() - at_file->mesh_bytes) /
                                      std::max(1.0, static_cast<double>(bytes));
      target_bytes = search_target();
    } else {
      if (calibration) trial.contents.coefficients->zstd_level = kSearchZstdLevel;
      auto built = build_shown(trial, search);
      if (!built.ok()) return built.error();
      bytes = built->file.size() - built->mesh_bytes;
      if (!level_dependent(parts.entry_encoding)) this_build = std::move(built.value());
    }
    room = target_bytes - fixed;
    const double coef_bytes = static_cast<double>(bytes) - fixed;
    const double rel = static_cast<double>(bytes) / target_bytes - 1.0;  // target_bytes > fixed > 0
    tries += (tries.empty() ? "" : ", ") + std::to_string(bytes);
    const double psnr = wavelet::psnr_db(ap->valid_squared_error, 1.0, ap->valid_values);
    const uint64_t kept = ap->stats.kept;
    const bool inside = std::fabs(rel) <= search.size_tolerance;
    if (search.trace) {
      char line[160];
      std::snprintf(line, sizeof line, "size fit: request %.0f thr %.6g kept %llu bytes %llu (%+.2f%%) psnr %.3f",
                    request, thr, static_cast<unsigned long long>(kept), static_cast<unsigned long long>(bytes),
                    rel * 100, psnr);
      search.trace(line);
    }
    // Below the target with everything kept is as good as the budget gets.
    const bool all_kept = kept >= total && rel < 0;
    if ((inside || all_kept) && (!best.applied || psnr > best.psnr_db)) {
      best_entries = std::move(trial.contents.coefficients);
      best.applied = std::move(ap.value());
      best.psnr_db = psnr;
      best.container_bytes = bytes;
      best.built = std::move(this_build);
    }
    if (last_coef_bytes > 0 && coef_bytes > 0 && coef_bytes != last_coef_bytes) {
      const double s = (psnr - last_psnr) / std::log(coef_bytes / last_coef_bytes);  // ratio > 0, != 1
      psnr_slope = std::isfinite(s) && s > 0 ? s : 0;
    }
    last_coef_bytes = coef_bytes;
    last_psnr = psnr;
    // Inside and not below half the tolerance is where the search stops: a
    // further try aims at the target from above, so it would be smaller than
    // this one and lose the best-PSNR pick (PSNR grows with the bytes).
    if ((inside && rel >= -search.size_tolerance / 2) || all_kept) break;
    if (rival && !inside && rival->psnr_per_log_bytes > 0) {
      const double estimate = estimate_at_rival(*rival, psnr, coef_bytes, fixed);
      if (estimate < rival->psnr_db - kRivalMarginDb) {
        if (search.trace) {
          char line[128];
          std::snprintf(line, sizeof line, "size fit: outranked: %.3f dB estimated at the rival's bytes, rival %.3f dB",
                        estimate, rival->psnr_db);
          search.trace(line);
        }
        CompactFit out;
        out.outranked = true;
        out.psnr_db = estimate;
        return out;
      }
    }
    // Correct the request by the measured cost per kept coefficient, and by
    // how far the histogram's count was from the count actually kept.
    if (kept == 0 || !(bytes > fixed)) {
      request = std::min(request * 4.0, static_cast<double>(total));
      continue;
    }
    const double per_coefficient = coef_bytes / static_cast<double>(kept);  // kept > 0, coef_bytes > 0 here
    if (bytes_per_coefficient) *bytes_per_coefficient = per_coefficient;
    double next = request * (room / per_coefficient) / static_cast<double>(kept);
    // Bytes per coefficient fall as more are kept, so the proportional step
    // overshoots; once two points exist, interpolate log bytes over log request.
    if (prev_request > 0 && prev_bytes > 0 && prev_request != request && prev_bytes != coef_bytes) {
      const double slope = std::log(coef_bytes / prev_bytes) / std::log(request / prev_request);  // both ratios != 1
      if (slope > 0.2 && slope < 5) next = request * std::pow(room / coef_bytes, 1.0 / slope);
    }
    if (rel < 0) under = std::max(under, request);
    else over = std::min(over, request);
    if (under > 0 && std::isfinite(over) && !(next > under && next < over)) next = std::sqrt(under * over);  // both > 0
    prev_request = request;
    prev_bytes = coef_bytes;
    request = std::min(next, static_cast<double>(total));
  }
  if (!best.applied)
    return make_error(ErrorCode::LimitExceeded, "could not bring the container within " +
                                                    std::to_string(search.size_tolerance * 100) + "% of " +
                                                    std::to_string(static_cast<uint64_t>(target_bytes)) +
                                                    " bytes (tried " + tries + ")");
  parts.contents.coefficients = std::move(best_entries);
  best.parts = std::move(parts);
  best.psnr_per_log_bytes = psnr_slope;
  return best;
}

Result<CompactFit> finish_at_file_level(const PassContext& ctx, const wavelet::MagnitudeHistogram& hist,
                                        CompactFit fit, const SizeSearch& search, int& iterations,
                                        SizeSearchCalibration& calibration, BuiltContainer& file) {
  const double target_bytes = search.target_bytes;
  // The file level's bytes over the search level's, as measured on each
  // miss. One build's factor is noisy (fish at 320x240, Mallat: 0.94 and
  // 0.98 on two neighbouring fits, so correcting by the last one alone
  // oscillated around the target); their mean damps it.
  double factor_sum = calibration.file_over_search;
  int factors = 1;
  if (fit.built) return keep_search_build(std::move(fit), search, file);
  for (int attempt = 0;; ++attempt) {
    if (!fit.parts.contents.coefficients)
      return make_error(ErrorCode::InvalidArgument, "finish_at_file_level: the fit has no coefficients");
    const uint64_t search_bytes = fit.container_bytes;
    fit.parts.contents.coefficients->zstd_level = calibration.file_level;
    fit.parts.contents.coefficients->check_by_reading = true;  // these bytes are written
    auto built = build_shown(fit.parts, search);
    if (!built.ok()) return built.error();
    const uint64_t bytes = built->file.size() - built->mesh_bytes;
    const double rel = static_cast<double>(bytes) / target_bytes - 1.0;  // target_bytes > 0 (checked by the caller)
    if (search.trace) {
      char line[96];
      std::snprintf(line, sizeof line, "size fit: file level %d: bytes %llu (%+.2f%%)", calibration.file_level,
                    static_cast<unsigned long long>(bytes), rel * 100);
      search.trace(line);
    }
    // Below the target with everything kept is as good as the budget gets.
    const bool all_kept = fit.applied && fit.applied->stats.kept >= hist.total_count() && rel < 0;
    if (std::fabs(rel) <= search.size_tolerance || all_kept) {
      fit.container_bytes = bytes;
      file = std::move(built.value());
      return fit;
    }
    if (attempt == 5)
      return make_error(ErrorCode::LimitExceeded, "could not bring the container within " +
                                                      std::to_string(search.size_tolerance * 100) + "% of " +
                                                      std::to_string(static_cast<uint64_t>(target_bytes)) +
                                                      " bytes at zstd level " + std::to_string(calibration.file_level) +
                                                      " (last " + std::to_string(bytes) + ")");
    // The level factor differs at this size: the mean of the ones measured.
    factor_sum += static_cast<double>(bytes) / std::max<double>(1.0, static_cast<double>(search_bytes));
    calibration.file_over_search = factor_sum / ++factors;
    // Aimed tighter than the band: a re-fit that the search's own tolerance
    // let land at +2.4% came out at +3.3% at the file's level (a 48-pixel
    // sphere at 10:1), five times in a row.
    SizeSearch tighter = search;
    tighter.size_tolerance = search.size_tolerance / 3;
    auto again = fit_to_size(ctx, hist, std::move(fit.parts), tighter, iterations, nullptr, &calibration);
    if (!again.ok()) return again.error();
    fit = std::move(again.value());
  }
}

}  // namespace wtex::encoder
