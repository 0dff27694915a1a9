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

TEST(ParallelForStatus, ReturnsTheErrorOfTheLowestFailingChunk) {
  for (int threads : {1, 2, 4}) {
    auto st = wtex::parallel_for_status(
        100,
        [](size_t b, size_t e) -> wtex::Status {
          for (size_t i = b; i < e; ++i)
            if (i == 40 || i == 90)
              return wtex::make_error(wtex::ErrorCode::InvalidData, "item " + std::to_string(i));
          return wtex::ok_status();
        },
        threads);
    ASSERT_FALSE(st.ok());
    // With 1 thread only item 40 is reached; with several, chunk order decides.
    EXPECT_EQ(st.error().detail(), "item 40") << threads;
  }
  EXPECT_TRUE(wtex::parallel_for_status(10, [](size_t, size_t) { return wtex::ok_status(); }, 2).ok());
  EXPECT_TRUE(wtex::parallel_for_status(0, [](size_t, size_t) { return wtex::ok_status(); }, 2).ok());
}
