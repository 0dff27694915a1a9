// Checks that need a real V4L2 camera; they skip, saying why, where there is
// none (this project's CI machines have none).
#include <gtest/gtest.h>

#include "capture/v4l2_source.h"
#include "capture_tool_util.h"

using namespace capture_tool;

TEST(RealCamera, ListShowsTheCamera) {
  const auto nodes = wtex::capture::list_video_nodes();
  if (nodes.empty()) GTEST_SKIP() << "no V4L2 camera on this machine (/dev/video* does not exist)";
  std::string log;
  ASSERT_EQ(wtex_test::run_program(capture_bin() + " --list", scratch(), &log), 0) << log;
  EXPECT_NE(log.find(nodes[0]), std::string::npos) << log;
  EXPECT_NE(log.find("Size:"), std::string::npos) << log;
}
