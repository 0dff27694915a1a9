// A one-line progress bar on a terminal, with the elapsed time of the stage
// and, once it has run a second, an estimate of the time left (ETA); plain
// "stage done/total" lines when stderr is not a terminal (CI logs), at most
// one line per 10 % so logs stay short.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

namespace wtex {

class ProgressBar {
 public:
  // `enabled` false prints nothing (--quiet).
  ProgressBar(std::FILE* out, bool enabled);
  // Reports `done` of `total` for `stage`; a new stage name starts a new line.
  // Safe from any thread (one report at a time).
  void update(const std::string& stage, size_t done, size_t total);
  // Ends the current line (if any) so later output starts on its own line.
  void finish();

 private:
  void update_locked(const std::string& stage, size_t done, size_t total);

  std::mutex mutex_;
  std::FILE* out_;
  bool enabled_, tty_;
  std::string stage_;
  int last_decile_ = -1;
  size_t last_done_ = 0;
  bool line_open_ = false;
  std::chrono::steady_clock::time_point stage_start_;
};

// Counts the items of a parallel loop as workers finish them and forwards
// (done, total) to `report` at most every 100 ms, from one thread at a time:
// a worker that finds another reporting goes on without waiting.
class ProgressCounter {
 public:
  using Report = std::function<void(size_t done, size_t total)>;
  // Reports (0, total) at once, so the stage's clock starts here.
  ProgressCounter(size_t total, Report report);
  void add(size_t n = 1);
  // Reports (total, total).
  void finish();

 private:
  size_t total_;
  Report report_;
  std::atomic<size_t> done_{0};
  std::atomic<int64_t> next_report_ns_{0};
  std::mutex reporting_;
};

}  // namespace wtex
