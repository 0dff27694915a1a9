// The three wtex-dwt commands, separated from argument parsing so each one
// reads as: load, validate, transform, write/report.
#pragma once

#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::wavelet::tool {

struct CommonArgs {
  std::string input;
  std::string wavelet = "db2";
  int levels = 1;
  std::string axes;  // "1,2,3"; empty = every axis
  int threads = 0;
  bool reference = false;  // use the plain reference transform
  // roundtrip only: pad non-periodic axes ("zero" | "smooth") instead of
  // requiring divisible lengths; empty = strict pywt-compatible mode.
  std::string padding;
  std::string periodic_axes;  // "3": axes never padded (need divisible lengths)
  bool quiet = false;         // roundtrip: no report
};

// Where forward/inverse write, and how.
struct OutputArgs {
  std::string path;
  bool no_sync = false;  // skip the fsync before the rename
  bool verbose = false;  // print read/transform/write seconds on stderr
};

// Each reads the input into one buffer, transforms it there (when no axis
// is padded) and writes the result from that same buffer.
Status run_forward(const CommonArgs& args, const OutputArgs& out);
Status run_inverse(const CommonArgs& args, const OutputArgs& out);
// Prints the report on stdout; keep_fractions each in (0, 1].
Status run_roundtrip(const CommonArgs& args, const std::vector<double>& keep_fractions);

}  // namespace wtex::wavelet::tool
