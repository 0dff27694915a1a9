#include "simulate/progress.h"

#include <cstdio>

namespace wtex::sim {

Progress::Progress(std::string label, size_t total, bool quiet, std::string unit)
    : stage_(label + " (" + unit + ")"), total_(total), bar_(stderr, !quiet) {}

Progress::~Progress() { bar_.finish(); }

void Progress::advance(size_t n) {
  done_ += n;
  bar_.update(stage_, done_ < total_ ? done_ : total_, total_);
}

}  // namespace wtex::sim
