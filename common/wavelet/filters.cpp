#include "common/wavelet/filters.h"

#include <cstdlib>
#include <string>

namespace wtex::wavelet {
namespace {

// Scaling filters p_k, normalised so that sum p_k = sqrt(2) and
// sum p_k^2 = 1.
//  - db1 (Haar): both taps are 1/sqrt(2).
//  - db2: the paper's eqs. (27)-(30), digit for digit.
//  - db4: the 8-tap extremal-phase (minimum-phase) Daubechies filter from the
//    standard published Daubechies table, normalised to sum sqrt(2).
// tests/common/wavelet/filters_test.cpp checks all three against PyWavelets'
// rec_lo and checks orthonormality (sum h^2 = 1, sum h = sqrt(2), double-
// shift orthogonality).
constexpr std::array<double, 2> kDb1 = {0.70710678118654752440, 0.70710678118654752440};
constexpr std::array<double, 4> kDb2 = {0.4829629131445341, 0.8365163037378077, 0.2241438680420134,
                                        -0.1294095225512603};
constexpr std::array<double, 8> kDb4 = {0.23037781330889650,  0.71484657055291570,  0.63088076792985890,
                                        -0.02798376941685985, -0.18703481171909309, 0.03084138183556076,
                                        0.03288301166688520,  -0.01059740178506903};

FilterBank make_bank(std::span<const double> p) {
  FilterBank b;
  b.length = static_cast<int>(p.size());
  const int F = b.length;
  for (int k = 0; k < F; ++k) {
    b.rec_lo[k] = p[k];
    b.rec_hi[k] = (k % 2 == 0 ? 1.0 : -1.0) * p[F - 1 - k];  // quadrature mirror: reverse + alternate signs
  }
  for (int k = 0; k < F; ++k) {
    b.dec_lo[k] = b.rec_lo[F - 1 - k];
    b.dec_hi[k] = b.rec_hi[F - 1 - k];
  }
  return b;
}

}  // namespace

Result<Wavelet> parse_wavelet(std::string_view name) {
  if (name == "db1" || name == "haar") return Wavelet::Db1;
  if (name == "db2") return Wavelet::Db2;
  if (name == "db4") return Wavelet::Db4;
  return make_error(ErrorCode::InvalidArgument,
                    "unknown wavelet '" + std::string(name) + "' (expected db1, haar, db2 or db4)");
}

const char* wavelet_name(Wavelet w) {
  switch (w) {
    case Wavelet::Db1: return "db1";
    case Wavelet::Db2: return "db2";
    case Wavelet::Db4: return "db4";
  }
  return "?";  // unreachable: the switch names every enumerator
}

std::span<const double> scaling_filter(Wavelet w) {
  switch (w) {
    case Wavelet::Db1: return kDb1;
    case Wavelet::Db2: return kDb2;
    case Wavelet::Db4: return kDb4;
  }
  std::abort();  // unreachable: the switch names every enumerator
}

const FilterBank& filter_bank(Wavelet w) {
  static const FilterBank banks[] = {make_bank(kDb1), make_bank(kDb2), make_bank(kDb4)};
  return banks[static_cast<int>(w)];
}

}  // namespace wtex::wavelet
