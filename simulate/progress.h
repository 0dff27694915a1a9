// Per-image progress of the simulator: a counter over the shared bar
// (common/core/progress_bar.h), nothing when quiet.
#pragma once

#include <cstddef>
#include <string>

#include "common/core/progress_bar.h"

namespace wtex::sim {

class Progress {
 public:
  // `unit` names what is counted ("images", "slices").
  Progress(std::string label, size_t total, bool quiet, std::string unit = "images");
  ~Progress();  // finishes the bar line
  void advance(size_t n = 1);

 private:
  std::string stage_;  // label and unit, as the bar shows them
  size_t total_;
  size_t done_ = 0;
  ProgressBar bar_;
};

}  // namespace wtex::sim
