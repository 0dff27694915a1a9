// Minimal data-parallel loop: splits [0, n) into contiguous chunks run on
// std::threads. Work items must be independent. Thread count: WTEX_THREADS if
// set, else std::thread::hardware_concurrency().
#pragma once

#include <cstddef>
#include <functional>

#include "common/core/result.h"

namespace wtex {

int default_thread_count();

// Calls fn(begin, end) on disjoint chunks covering [0, n). threads <= 0 means
// default_thread_count(). With one thread (or n small) it runs inline; a
// chunk that gets no thread (none can be created) runs on the caller's. An
// exception from any chunk is rethrown on the caller's thread once every
// chunk has ended (the lowest chunk's, when several throw).
void parallel_for(size_t n, const std::function<void(size_t, size_t)>& fn, int threads = 0);

// The same for work that can fail: fn(begin, end) returns a Status. Every
// chunk runs to its end or its first error; the error of the lowest-numbered
// failing chunk is returned, so the message does not depend on scheduling.
Status parallel_for_status(size_t n, const std::function<Status(size_t, size_t)>& fn, int threads = 0);

}  // namespace wtex
