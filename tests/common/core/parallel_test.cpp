#include "common/core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <stdexcept>
#include <string>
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

// An exception in a worker's chunk (host memory running out) must reach the
// caller, after every chunk has ended, instead of ending the process from
// the worker thread; with several, the lowest chunk's.
TEST(ParallelFor, AnExceptionInAnyChunkReachesTheCallerAfterEveryChunkEnded) {
  for (int threads : {1, 2, 4}) {
    std::atomic<int> finished{0};
    bool caught = false;
    try {
      wtex::parallel_for(
          100,
          [&](size_t b, size_t e) {
            for (size_t i = b; i < e; ++i)
              if (i == 60) throw std::bad_alloc();  // in the last chunk's thread for 2 and 4 threads
            finished++;
          },
          threads);
    } catch (const std::bad_alloc&) {
      caught = true;
    }
    EXPECT_TRUE(caught) << threads;
    // Every chunk that did not throw ran to its end before the rethrow.
    EXPECT_EQ(finished.load(), threads == 1 ? 0 : threads - 1) << threads;
  }
  // Two chunks throw: the lower one's exception is the one the caller sees.
  try {
    wtex::parallel_for(
        4, [](size_t b, size_t) { throw std::runtime_error("chunk " + std::to_string(b)); }, 4);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "chunk 0");
  }
}
