#include "common/core/progress_bar.h"

#include <unistd.h>

#include <algorithm>

namespace wtex {

ProgressBar::ProgressBar(std::FILE* out, bool enabled)
    : out_(out), enabled_(enabled), tty_(enabled && out && ::isatty(::fileno(out))) {}

namespace {

// " eta 12 s" once the stage has run a second and is partly done: before
// that the rate is too noisy to extrapolate.
std::string eta_text(double seconds, double share) {
  if (seconds < 1.0 || share <= 0.0 || share >= 1.0) return "";
  // share > 0 checked above: the rate is finite.
  const double left = seconds * (1.0 - share) / share;
  char buf[32];
  std::snprintf(buf, sizeof buf, "  eta %.0f s", left);
  return buf;
}

}  // namespace

void ProgressBar::update(const std::string& stage, size_t done, size_t total) {
  if (!enabled_ || !out_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  update_locked(stage, done, total);
}

void ProgressBar::update_locked(const std::string& stage, size_t done, size_t total) {
  const auto now = std::chrono::steady_clock::now();
  // A new stage, or the same stage starting over (another pass).
  if (stage != stage_ || done < last_done_) {
    finish();
    stage_ = stage;
    stage_start_ = now;
    last_decile_ = -1;
  }
  last_done_ = done;
  // total = 0: a stage with nothing to do counts as complete.
  const double share = total > 0 ? std::min(1.0, static_cast<double>(done) / static_cast<double>(total)) : 1.0;
  const double seconds = std::chrono::duration<double>(now - stage_start_).count();
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(share * kWidth);
    std::string bar(static_cast<size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(out_, "\r%-24s [%s] %3d%%  %zu/%zu  %.1f s%s    ", stage.c_str(), bar.c_str(),
                 static_cast<int>(share * 100), done, total, seconds, eta_text(seconds, share).c_str());
    std::fflush(out_);
    line_open_ = true;
    if (done >= total) finish();
    return;
  }
  const int decile = static_cast<int>(share * 10);
  if (decile == last_decile_) return;
  last_decile_ = decile;
  std::fprintf(out_, "%-24s %3d%%  %zu/%zu  %.1f s%s\n", stage.c_str(), decile * 10, done, total, seconds,
               eta_text(seconds, share).c_str());
}

void ProgressBar::finish() {
  if (line_open_ && out_) std::fprintf(out_, "\n");
  line_open_ = false;
}

}  // namespace wtex

namespace wtex {

namespace {

int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

ProgressCounter::ProgressCounter(size_t total, Report report) : total_(total), report_(std::move(report)) {
  if (report_) report_(0, total_);
  next_report_ns_ = now_ns() + 100'000'000;
}

void ProgressCounter::add(size_t n) {
  done_.fetch_add(n);
  if (!report_ || now_ns() < next_report_ns_.load()) return;
  std::unique_lock<std::mutex> lock(reporting_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  next_report_ns_ = now_ns() + 100'000'000;
  // Read under the lock, so reports never go backwards (a smaller count
  // would read as a new pass). The end is finish()'s, once all are done.
  report_(std::min(done_.load(), total_ > 0 ? total_ - 1 : 0), total_);
}

void ProgressCounter::finish() {
  std::lock_guard<std::mutex> lock(reporting_);
  if (report_) report_(total_, total_);
}

}  // namespace wtex
