#include "common/wavelet/sparse_selection.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace wtex::wavelet {

int MagnitudeHistogram::bin_of(double magnitude) {
  // double -> float rounding is monotone, so bins stay in magnitude order.
  const uint32_t bits = std::bit_cast<uint32_t>(static_cast<float>(std::fabs(magnitude)));
  return static_cast<int>(bits >> 19);  // sign bit is 0: 12 bits left
}

MagnitudeHistogram::MagnitudeHistogram() : counts_(kBins, 0), energy_(kBins, 0.0) {}

template <typename T>
Status MagnitudeHistogram::add(std::span<const T> coeffs) {
  for (T c : coeffs) {
    if (!std::isfinite(c)) return make_error(ErrorCode::InvalidData, "sparse selection: NaN or infinite coefficient");
    const size_t b = static_cast<size_t>(bin_of(c));
    counts_[b] += 1;
    energy_[b] += static_cast<double>(c) * static_cast<double>(c);
  }
  return ok_status();
}

void MagnitudeHistogram::reset() {
  std::fill(counts_.begin(), counts_.end(), 0);
  std::fill(energy_.begin(), energy_.end(), 0.0);
}

void MagnitudeHistogram::merge(const MagnitudeHistogram& other) {
  for (size_t b = 0; b < counts_.size(); ++b) {
    counts_[b] += other.counts_[b];
    energy_[b] += other.energy_[b];
  }
}

uint64_t MagnitudeHistogram::total_count() const {
  uint64_t n = 0;
  for (uint64_t c : counts_) n += c;
  return n;
}

double MagnitudeHistogram::total_energy() const {
  double e = 0;
  for (double v : energy_) e += v;
  return e;
}

BoundaryBin boundary_for_keep_count(const MagnitudeHistogram& h, uint64_t keep) {
  BoundaryBin out;
  if (keep == 0) return out;  // keep nothing
  uint64_t above = 0;
  for (int b = MagnitudeHistogram::kBins; b-- > 0;) {
    const uint64_t c = h.count(b);
    if (above + c >= keep) {
      out.bin = b;
      out.count_above = above;
      out.need = keep - above;
      return out;
    }
    above += c;
  }
  out.keep_all = true;  // asked for more than there are
  return out;
}

BoundaryBin boundary_for_max_error(const MagnitudeHistogram& h, double max_squared_error) {
  BoundaryBin out;
  double below = 0;
  for (int b = 0; b < MagnitudeHistogram::kBins; ++b) {
    if (below + h.energy(b) > max_squared_error) {
      out.bin = b;
      out.energy_below = below;
      out.budget = max_squared_error - below;
      return out;
    }
    below += h.energy(b);
  }
  return out;  // everything fits in the budget: keep nothing
}

template <typename T>
void collect_bin(std::span<const T> coeffs, int bin, std::vector<double>& magnitudes) {
  for (T c : coeffs) {
    if (MagnitudeHistogram::bin_of(c) == bin) magnitudes.push_back(std::fabs(static_cast<double>(c)));
  }
}

double threshold_for_keep_count(const BoundaryBin& boundary, std::vector<double> values) {
  if (boundary.bin < 0) return boundary.keep_all ? 0.0 : std::numeric_limits<double>::infinity();
  if (boundary.need == 0 || values.size() < boundary.need) {
    // The bin lists disagree with the histogram: a shard changed in between.
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::nth_element(values.begin(), values.begin() + static_cast<long>(boundary.need - 1), values.end(),
                   std::greater<double>());
  return values[boundary.need - 1];
}

double threshold_for_max_error(const BoundaryBin& boundary, std::vector<double> values) {
  if (boundary.bin < 0) return std::numeric_limits<double>::infinity();
  std::sort(values.begin(), values.end());
  double dropped = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    // Values equal to the first one that does not fit are kept too (the rule
    // is |c| >= threshold), which can only lower the dropped energy.
    if (dropped + values[i] * values[i] > boundary.budget) return values[i];
    dropped += values[i] * values[i];
  }
  return std::numeric_limits<double>::quiet_NaN();  // histogram said the bin does not fit
}

void SelectionStats::merge(const SelectionStats& o) {
  kept += o.kept;
  dropped += o.dropped;
  kept_energy += o.kept_energy;
  dropped_energy += o.dropped_energy;
}

template <typename T>
SelectionStats apply_threshold(std::span<T> coeffs, double threshold, std::vector<size_t>* kept_positions) {
  SelectionStats s;
  if (kept_positions) kept_positions->clear();
  // The dropped energy in four interleaved sums: one running sum is a chain
  // of dependent additions over every coefficient, which set this loop's speed.
  double dropped[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < coeffs.size(); ++i) {
    T& c = coeffs[i];
    const double v = static_cast<double>(c);
    if (v != 0 && std::fabs(v) >= threshold) {
      s.kept += 1;
      s.kept_energy += v * v;
      if (kept_positions) kept_positions->push_back(i);
    } else {
      dropped[i & 3] += v * v;
      c = T(0);
    }
  }
  s.dropped = coeffs.size() - s.kept;
  s.dropped_energy = (dropped[0] + dropped[1]) + (dropped[2] + dropped[3]);
  return s;
}

namespace {

template <typename T>
Result<Selection> run_selection(std::span<const std::span<T>> blocks, bool by_count, uint64_t keep, double max_err) {
  MagnitudeHistogram merged;
  for (const auto& b : blocks) {
    MagnitudeHistogram part;
    WTEX_TRY(part.add(std::span<const T>(b.data(), b.size())));
    merged.merge(part);
  }
  const BoundaryBin boundary = by_count ? boundary_for_keep_count(merged, keep) : boundary_for_max_error(merged, max_err);
  std::vector<double> values;
  if (boundary.bin >= 0) {
    for (const auto& b : blocks) collect_bin(std::span<const T>(b.data(), b.size()), boundary.bin, values);
  }
  Selection out;
  out.threshold = by_count ? threshold_for_keep_count(boundary, std::move(values))
                           : threshold_for_max_error(boundary, std::move(values));
  if (std::isnan(out.threshold)) {
    return make_error(ErrorCode::InvalidData, "sparse selection: bin values disagree with the merged histogram");
  }
  for (const auto& b : blocks) out.stats.merge(apply_threshold(b, out.threshold));
  return out;
}

}  // namespace

template <typename T>
Result<Selection> keep_largest(std::span<const std::span<T>> blocks, uint64_t keep) {
  return run_selection(blocks, true, keep, 0.0);
}

template <typename T>
Result<Selection> keep_within_error(std::span<const std::span<T>> blocks, double max_squared_error) {
  if (!(max_squared_error >= 0)) return make_error(ErrorCode::InvalidArgument, "error budget must be >= 0");
  return run_selection(blocks, false, 0, max_squared_error);
}

double squared_error_for_psnr(double psnr_db, double peak, uint64_t count) {
  return static_cast<double>(count) * peak * peak / std::pow(10.0, psnr_db / 10.0);  // pow(10, x) > 0 for any finite x
}

double psnr_db(double squared_error, double peak, uint64_t count) {
  // Zero error (or an empty tensor) has no finite PSNR.
  if (squared_error <= 0 || count == 0) return std::numeric_limits<double>::infinity();
  const double mse = squared_error / static_cast<double>(count);
  return 10.0 * std::log10(peak * peak / mse);  // mse > 0 here; peak 0 gives -inf, which is honest
}

template Status MagnitudeHistogram::add<float>(std::span<const float>);
template Status MagnitudeHistogram::add<double>(std::span<const double>);
template void collect_bin<float>(std::span<const float>, int, std::vector<double>&);
template void collect_bin<double>(std::span<const double>, int, std::vector<double>&);
template SelectionStats apply_threshold<float>(std::span<float>, double, std::vector<size_t>*);
template SelectionStats apply_threshold<double>(std::span<double>, double, std::vector<size_t>*);
template Result<Selection> keep_largest<float>(std::span<const std::span<float>>, uint64_t);
template Result<Selection> keep_largest<double>(std::span<const std::span<double>>, uint64_t);
template Result<Selection> keep_within_error<float>(std::span<const std::span<float>>, double);
template Result<Selection> keep_within_error<double>(std::span<const std::span<double>>, double);

}  // namespace wtex::wavelet
