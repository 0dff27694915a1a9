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
};

Status run_forward(const CommonArgs& args, const std::string& output);
Status run_inverse(const CommonArgs& args, const std::string& output);
// Prints the report on stdout; keep_fractions each in (0, 1].
Status run_roundtrip(const CommonArgs& args, const std::vector<double>& keep_fractions);

}  // namespace wtex::wavelet::tool
