#include "common/core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

TEST(ParallelFor, CoversEveryIndexExactlyOnce) {
  for (int threads : {1, 2, 3, 7}) {
    for (size_t n : {size_t(0), size_t(1), size_t(5), size_t(1000)}) {
      std::vector<std::atomic<int>> hits(n);
      wtex::parallel_for(
          n, [&](size_t b, size_t e) {
            for (size_t i = b; i < e; ++i) hits[i]++;
          },
          threads);
      for (size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "n=" << n << " threads=" << threads;
    }
  }
}
