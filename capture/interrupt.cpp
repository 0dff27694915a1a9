// SIGINT/SIGTERM -> a flag (see interrupt.h).
#include "capture/interrupt.h"

#include <signal.h>
#include <time.h>

#include <cerrno>
#include <cmath>

namespace wtex::capture {

namespace {

volatile sig_atomic_t g_interrupted = 0;

void on_signal(int) { g_interrupted = 1; }

}  // namespace

void install_interrupt_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: blocking calls must return EINTR
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupted() { return g_interrupted != 0; }
void set_interrupted(bool value) { g_interrupted = value ? 1 : 0; }

bool interruptible_sleep(double seconds) {
  if (!(seconds > 0)) return !interrupted();
  timespec left{};
  left.tv_sec = static_cast<time_t>(std::floor(seconds));
  left.tv_nsec = static_cast<long>((seconds - std::floor(seconds)) * 1e9);
  while (!interrupted()) {
    timespec rest{};
    if (nanosleep(&left, &rest) == 0) return !interrupted();
    if (errno != EINTR) return !interrupted();
    left = rest;
  }
  return false;
}

}  // namespace wtex::capture
