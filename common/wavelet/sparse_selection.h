// Global sparse selection of wavelet coefficients across many blocks (and,
// later, many machines). It is a map/reduce in three steps so that shards
// only exchange small summaries:
//   1. each shard adds its coefficients to a MagnitudeHistogram; histograms
//      merge by addition; boundary_for_*() finds the bin holding the threshold;
//   2. each shard collects the magnitudes falling in that one bin; the lists
//      are concatenated and threshold_for_*() turns them into an exact value;
//   3. each shard applies the threshold; SelectionStats merge by addition.
// Rule: a coefficient is kept iff c != 0 and |c| >= threshold. With
// periodization the transform is orthonormal, so the dropped energy equals the
// squared reconstruction error (Parseval).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/core/result.h"

namespace wtex::wavelet {

class MagnitudeHistogram {
 public:
  // Bins are the top 12 bits of |c| as an IEEE float32 (8 exponent + 4
  // mantissa bits, a ~6% magnitude range each), so bin order is magnitude
  // order.
  static constexpr int kBins = 4096;
  static int bin_of(double magnitude);

  MagnitudeHistogram();
  // InvalidData on NaN or infinite coefficients (they cannot be ranked).
  template <typename T>
  Status add(std::span<const T> coeffs);
  void merge(const MagnitudeHistogram& other);
  // Every bin back to zero, keeping the memory (a scratch reused per face).
  void reset();
  // Adds one bin's figures, as merge() adds another histogram's (a histogram
  // rebuilt from its nonzero bins, sent between processes).
  void add_bin(int bin, uint64_t count, double energy) {
    counts_[static_cast<size_t>(bin)] += count;
    energy_[static_cast<size_t>(bin)] += energy;
  }

  uint64_t count(int bin) const { return counts_[static_cast<size_t>(bin)]; }
  double energy(int bin) const { return energy_[static_cast<size_t>(bin)]; }
  uint64_t total_count() const;
  double total_energy() const;

 private:
  std::vector<uint64_t> counts_;
  std::vector<double> energy_;
};

struct BoundaryBin {
  int bin = -1;              // bin holding the threshold; -1: none needed (see `all`)
  bool keep_all = false;     // bin == -1: keep every nonzero (true) or nothing (false)
  uint64_t count_above = 0;  // coefficients in bins above `bin`: all kept
  double energy_below = 0;   // energy of bins below `bin`: all dropped
  uint64_t need = 0;         // keep-count mode: values of `bin` still to keep
  double budget = 0;         // error mode: energy that may still be dropped inside `bin`
};

// Keep the `keep` largest magnitudes.
BoundaryBin boundary_for_keep_count(const MagnitudeHistogram& merged, uint64_t keep);
// Drop the smallest magnitudes while the dropped energy stays <= max_squared_error.
BoundaryBin boundary_for_max_error(const MagnitudeHistogram& merged, double max_squared_error);

// Step 2: appends |c| of the coefficients in `bin` to `magnitudes`.
template <typename T>
void collect_bin(std::span<const T> coeffs, int bin, std::vector<double>& magnitudes);

// Exact thresholds from the concatenated bin values (order irrelevant).
// +infinity keeps nothing; 0 keeps every nonzero coefficient.
double threshold_for_keep_count(const BoundaryBin& boundary, std::vector<double> bin_magnitudes);
double threshold_for_max_error(const BoundaryBin& boundary, std::vector<double> bin_magnitudes);

struct SelectionStats {
  uint64_t kept = 0;
  uint64_t dropped = 0;        // includes coefficients that were already zero
  double kept_energy = 0;
  double dropped_energy = 0;   // sum of squares of the zeroed coefficients
  void merge(const SelectionStats& o);
};

// Step 3: zeroes every coefficient that the rule drops. `kept_positions`,
// when given, receives the indices of the kept ones in ascending order.
template <typename T>
SelectionStats apply_threshold(std::span<T> coeffs, double threshold, std::vector<size_t>* kept_positions = nullptr);

// All three steps in one process over a list of blocks (each block a shard).
struct Selection {
  double threshold = 0;
  SelectionStats stats;
};
template <typename T>
Result<Selection> keep_largest(std::span<const std::span<T>> blocks, uint64_t keep);
template <typename T>
Result<Selection> keep_within_error(std::span<const std::span<T>> blocks, double max_squared_error);

// Error budget for a PSNR target: count * peak^2 / 10^(psnr/10).
double squared_error_for_psnr(double psnr_db, double peak, uint64_t count);
// 10 log10(peak^2 / mse); +infinity for zero error.
double psnr_db(double squared_error, double peak, uint64_t count);

}  // namespace wtex::wavelet
