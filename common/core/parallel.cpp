#include "common/core/parallel.h"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <optional>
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
  // An exception in a chunk (std::bad_alloc when host memory runs out)
  // would end the process from a worker thread: each chunk keeps its own,
  // every thread is joined, and the lowest chunk's is rethrown here, on the
  // caller's thread, where the tool's main turns it into an error message.
  const size_t chunk = (n + t - 1) / t;
  std::vector<std::exception_ptr> thrown(t);
  const auto run = [&fn, &thrown, chunk, n](size_t i) {
    try {
      fn(i * chunk, std::min(n, i * chunk + chunk));
    } catch (...) {
      thrown[i] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  try {
    pool.reserve(t - 1);
    for (size_t i = 1; i < t && i * chunk < n; ++i) pool.emplace_back(run, i);
  } catch (...) {
    // No thread to be had (or no memory for one): the chunks that did not
    // get one run on this thread below instead.
  }
  const size_t started = pool.size() + 1;
  run(0);
  for (size_t i = started; i < t && i * chunk < n; ++i) run(i);
  for (auto& th : pool) th.join();
  for (const std::exception_ptr& e : thrown)
    if (e) std::rethrow_exception(e);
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
