// Per-image progress on stderr: a redrawn bar on a terminal, one line per 10 %
// otherwise, nothing when quiet.
#pragma once

#include <cstddef>
#include <string>

namespace wtex::sim {

class Progress {
 public:
  // `unit` names what is counted ("images", "slices").
  Progress(std::string label, size_t total, bool quiet, std::string unit = "images");
  ~Progress();  // finishes the bar line
  void advance(size_t n = 1);

 private:
  std::string label_;
  std::string unit_;
  size_t total_;
  size_t done_ = 0;
  bool quiet_;
  bool tty_;
  int last_decile_ = -1;
  bool finished_ = false;
};

}  // namespace wtex::sim
