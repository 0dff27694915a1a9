#include "encoder/simulate/progress.h"

#include <cstdio>
#include <unistd.h>

namespace wtex::sim {

Progress::Progress(std::string label, size_t total, bool quiet, std::string unit)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), quiet_(quiet), tty_(isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() {
  if (!quiet_ && tty_ && done_ > 0 && !finished_) std::fprintf(stderr, "\n");
}

void Progress::advance(size_t n) {
  done_ += n;
  if (quiet_ || total_ == 0) return;
  const size_t shown = done_ < total_ ? done_ : total_;
  if (tty_) {
    constexpr int kWidth = 40;
    const int filled = static_cast<int>(kWidth * shown / total_);
    std::fprintf(stderr, "\r%s [", label_.c_str());
    for (int i = 0; i < kWidth; ++i) std::fputc(i < filled ? '#' : ' ', stderr);
    std::fprintf(stderr, "] %zu/%zu %s", shown, total_, unit_.c_str());
    if (shown == total_) {
      std::fprintf(stderr, "\n");
      finished_ = true;
    }
    std::fflush(stderr);
    return;
  }
  const int decile = static_cast<int>(10 * shown / total_);
  if (decile != last_decile_) {
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %zu/%zu %s (%zu%%)\n", label_.c_str(), shown, total_, unit_.c_str(), 100 * shown / total_);
  }
}

}  // namespace wtex::sim
