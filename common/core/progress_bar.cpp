#include "common/core/progress_bar.h"

#include <unistd.h>

#include <algorithm>

namespace wtex {

ProgressBar::ProgressBar(std::FILE* out, bool enabled)
    : out_(out), enabled_(enabled), tty_(enabled && out && ::isatty(::fileno(out))) {}

void ProgressBar::update(const std::string& stage, size_t done, size_t total) {
  if (!enabled_ || !out_) return;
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
    std::fprintf(out_, "\r%-24s [%s] %3d%%  %zu/%zu  %.1f s ", stage.c_str(), bar.c_str(),
                 static_cast<int>(share * 100), done, total, seconds);
    std::fflush(out_);
    line_open_ = true;
    if (done >= total) finish();
    return;
  }
  const int decile = static_cast<int>(share * 10);
  if (decile == last_decile_) return;
  last_decile_ = decile;
  std::fprintf(out_, "%-24s %3d%%  %zu/%zu  %.1f s\n", stage.c_str(), decile * 10, done, total, seconds);
}

void ProgressBar::finish() {
  if (line_open_ && out_) std::fprintf(out_, "\n");
  line_open_ = false;
}

}  // namespace wtex
