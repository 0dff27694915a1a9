#include "common/core/parallel.h"

#include <algorithm>
#include <optional>
#include <cstdlib>
#include <thread>
#include <vector>

namespace wtex {

int default_thread_count() {
  if (const char* env = std::getenv("WTEX_THREADS")) {
    int n = std::atoi(env);
    if (n > 0) return n;
  }
  unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

void parallel_for(size_t n, const std::function<void(size_t, size_t)>& fn, int threads) {
  if (n == 0) return;
  size_t t = static_cast<size_t>(threads > 0 ? threads : default_thread_count());
  t = std::min(t, n);
  if (t <= 1) {
    fn(0, n);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(t - 1);
  size_t chunk = (n + t - 1) / t;
  for (size_t i = 1; i < t; ++i) {
    size_t b = i * chunk, e = std::min(n, b + chunk);
    if (b >= e) break;
    pool.emplace_back([&fn, b, e] { fn(b, e); });
  }
  fn(0, std::min(n, chunk));
  for (auto& th : pool) th.join();
}

Status parallel_for_status(size_t n, const std::function<Status(size_t, size_t)>& fn, int threads) {
  // One result slot per chunk start; parallel_for's chunks are contiguous, so
  // the slot of a chunk's first index orders the errors.
  std::vector<std::optional<Error>> errors(n == 0 ? 0 : n);
  parallel_for(
      n,
      [&](size_t b, size_t e) {
        Status st = fn(b, e);
        if (!st.ok()) errors[b] = st.error();
      },
      threads);
  for (auto& e : errors)
    if (e) return *e;
  return ok_status();
}

}  // namespace wtex
