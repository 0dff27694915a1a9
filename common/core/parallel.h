// Minimal data-parallel loop: splits [0, n) into contiguous chunks run on
// std::threads. Work items must be independent. Thread count: WTEX_THREADS if
// set, else std::thread::hardware_concurrency().
#pragma once

#include <cstddef>
#include <functional>

namespace wtex {

int default_thread_count();

// Calls fn(begin, end) on disjoint chunks covering [0, n). threads <= 0 means
// default_thread_count(). With one thread (or n small) it runs inline.
void parallel_for(size_t n, const std::function<void(size_t, size_t)>& fn, int threads = 0);

}  // namespace wtex
