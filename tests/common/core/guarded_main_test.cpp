#include "common/core/guarded_main.h"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>

// An exception escaping a tool's body is an error line on stderr and exit
// status 1, not std::terminate; a normal return passes through.
TEST(GuardedMain, TurnsAnEscapedExceptionIntoAnErrorLineAndStatusOne) {
  EXPECT_EQ(wtex::guarded_main("wtex-test", [] { return 3; }), 3);

  testing::internal::CaptureStderr();
  EXPECT_EQ(wtex::guarded_main("wtex-test", []() -> int { throw std::bad_alloc(); }), 1);
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("wtex-test: OutOfMemory: out of host memory (std::bad_alloc); free memory"), std::string::npos)
      << err;

  testing::internal::CaptureStderr();
  EXPECT_EQ(wtex::guarded_main("wtex-test", []() -> int { throw std::bad_alloc(); }, "try a smaller frame"), 1);
  err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("(std::bad_alloc); try a smaller frame"), std::string::npos) << err;

  testing::internal::CaptureStderr();
  EXPECT_EQ(wtex::guarded_main("wtex-test", []() -> int { throw std::logic_error("a broken invariant"); }), 1);
  err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("wtex-test: internal error: a broken invariant"), std::string::npos) << err;

  testing::internal::CaptureStderr();
  EXPECT_EQ(wtex::guarded_main("wtex-test", []() -> int { throw 7; }), 1);
  err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("wtex-test: internal error: an uncaught exception of unknown type"), std::string::npos) << err;
}
