// A one-line progress bar on a terminal, with the elapsed time of the stage;
// plain "stage done/total" lines when stderr is not a terminal (CI logs), at
// most one line per 10 % so logs stay short.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace wtex {

class ProgressBar {
 public:
  // `enabled` false prints nothing (--quiet).
  ProgressBar(std::FILE* out, bool enabled);
  // Reports `done` of `total` for `stage`; a new stage name starts a new line.
  void update(const std::string& stage, size_t done, size_t total);
  // Ends the current line (if any) so later output starts on its own line.
  void finish();

 private:
  std::FILE* out_;
  bool enabled_, tty_;
  std::string stage_;
  int last_decile_ = -1;
  size_t last_done_ = 0;
  bool line_open_ = false;
  std::chrono::steady_clock::time_point stage_start_;
};

}  // namespace wtex
