#include "common/core/progress_bar.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

std::string run_and_read(void (*drive)(wtex::ProgressBar&), bool enabled = true) {
  std::FILE* f = std::tmpfile();  // not a terminal: the line-per-10% form
  EXPECT_NE(f, nullptr);
  {
    wtex::ProgressBar bar(f, enabled);
    drive(bar);
    bar.finish();
  }
  std::rewind(f);
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) out += buf;
  std::fclose(f);
  return out;
}

size_t count_lines(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(ProgressBar, LogsOneLinePerTenPercentWhenNotATerminal) {
  const std::string out = run_and_read([](wtex::ProgressBar& b) {
    for (size_t i = 0; i <= 1000; ++i) b.update("wavelet", i, 1000);
  });
  EXPECT_EQ(count_lines(out), 11u) << out;  // 0 %, 10 %, ..., 100 %
  EXPECT_NE(out.find("wavelet"), std::string::npos);
  EXPECT_NE(out.find("100%  1000/1000"), std::string::npos) << out;
}

TEST(ProgressBar, ANewStageOrARestartedPassStartsOver) {
  const std::string out = run_and_read([](wtex::ProgressBar& b) {
    b.update("load", 1, 1);
    b.update("pass", 10, 10);
    b.update("pass", 0, 10);  // the same stage again: a second pass
    b.update("pass", 10, 10);
  });
  // load 100 %; pass 100 %; the second pass from 0 % and again at 100 %.
  EXPECT_EQ(count_lines(out), 4u) << out;
  EXPECT_NE(out.find("pass                       0%  0/10"), std::string::npos) << out;
}

TEST(ProgressBar, DisabledPrintsNothingAndEmptyStagesCountAsDone) {
  EXPECT_TRUE(run_and_read([](wtex::ProgressBar& b) { b.update("x", 5, 10); }, false).empty());
  const std::string out = run_and_read([](wtex::ProgressBar& b) { b.update("empty", 0, 0); });
  EXPECT_NE(out.find("100%"), std::string::npos) << out;
}

}  // namespace

namespace {

// Workers on four threads count 20,000 items: the reports start at 0, never
// go backwards (a smaller count would read as a new pass), never claim the
// end before finish(), and finish() reports the total.
TEST(ProgressCounter, ReportsFromAnyThreadInOrderAndEndsAtTheTotal) {
  std::mutex m;
  std::vector<size_t> seen;
  const size_t total = 20000;
  wtex::ProgressCounter counter(total, [&](size_t done, size_t t) {
    std::lock_guard<std::mutex> lock(m);  // the counter serializes reports; this guards the vector only
    EXPECT_EQ(t, total);
    seen.push_back(done);
  });
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w)
    workers.emplace_back([&] {
      for (size_t i = 0; i < total / 4; ++i) {
        counter.add();
        if (i % 1000 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(30));
      }
    });
  for (auto& t : workers) t.join();
  counter.finish();
  ASSERT_GE(seen.size(), 3u) << "the start, at least one report in between (150 ms of sleeps per worker, reports every 100 ms), the end";
  EXPECT_EQ(seen.front(), 0u);
  EXPECT_EQ(seen.back(), total);
  for (size_t i = 1; i + 1 < seen.size(); ++i) {
    EXPECT_GE(seen[i], seen[i - 1]);
    EXPECT_LT(seen[i], total);
  }
}

}  // namespace
