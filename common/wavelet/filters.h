// Orthonormal Daubechies filter banks, all generated from one table of
// scaling (low-pass reconstruction) filters. Where each table row comes from
// is documented in filters.cpp and docs/wavelet.md.
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "common/core/result.h"

namespace wtex::wavelet {

enum class Wavelet { Db1, Db2, Db4 };

inline constexpr int kMaxFilterTaps = 8;  // db4

// "db1" (alias "haar"), "db2", "db4". Anything else is InvalidArgument with
// the accepted names in the message.
Result<Wavelet> parse_wavelet(std::string_view name);
const char* wavelet_name(Wavelet w);

// The four filters in pywt's naming. rec_lo is the scaling filter p_k
// (paper eqs. 27-30 for db2); rec_hi[k] = (-1)^k p[F-1-k] (eqs. 31-34 up to
// the index origin); dec_* are the time reverses of rec_*.
struct FilterBank {
  int length = 0;  // F, even
  std::array<double, kMaxFilterTaps> dec_lo{}, dec_hi{}, rec_lo{}, rec_hi{};
};

std::span<const double> scaling_filter(Wavelet w);
const FilterBank& filter_bank(Wavelet w);

}  // namespace wtex::wavelet
