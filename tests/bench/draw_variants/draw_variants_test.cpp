// bench_draw_variants end to end on the small sphere: it prints a ratio for
// every variant (the built-in shader's is 1) and, on lavapipe, the floor of
// each kind of frame from its one-thread rows; a variant whose edit is no
// longer in the shader stops the program instead of timing the unedited one.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/runtime/headless/runtime_test_util.h"

namespace {
namespace fs = std::filesystem;

std::string bench() {
  runtime_test::select_lavapipe();
  return runtime_test::bin("bench_draw_variants").string() + " " + runtime_test::sphere_container().string() +
         " --views 10 --width 64 --height 48 --validation";
}

TEST(BenchDrawVariants, PrintsEveryVariantWithARatio) {
  std::string log;
  ASSERT_EQ(runtime_test::run(bench(), &log), 0) << log;
  for (const char* name : {"as built, recompiled from shaders/", "light loop bound read from the uniform buffer",
                           "llvmpipe's atan(s, c) for the lobe angle", "no residual fetches",
                           "constant colour (no fetch, no reflection model)", "RGBA32F target (--frame-format float)",
                           "whole target cleared every frame", "albedo and residual fetches only (no reflection model)",
                           "as built, one llvmpipe thread (LP_NUM_THREADS=1)", "two residual slots, one llvmpipe thread"})
    EXPECT_NE(log.find(name), std::string::npos) << name << "\n" << log;
  // On lavapipe the one-thread rows give the floor: one thread's work over
  // the cores, a positive time for each kind of frame.
  const size_t floor_at = log.find("floor on ");
  ASSERT_NE(floor_at, std::string::npos) << log;
  unsigned cores = 0;
  double redraw = 0, new_view = 0, orbit = 0;
  ASSERT_EQ(std::sscanf(log.c_str() + floor_at,
                        "floor on %u cores (one thread's work spread over every core, no overhead): redraw %lf ms, "
                        "new view (decode + redraw) %lf ms, smooth-orbit redraw (two slots) %lf ms",
                        &cores, &redraw, &new_view, &orbit),
            4)
      << log;
  EXPECT_GT(redraw, 0.0);
  // The new view adds its decode to the same redraw.
  EXPECT_GT(new_view, redraw);
  EXPECT_GT(orbit, 0.0);
  // The first row is the reference: its ratio to itself is exactly 1.
  std::istringstream lines(log);
  std::string line;
  bool found = false;
  while (std::getline(lines, line))
    if (line.rfind("as built ", 0) == 0 && line.find("recompiled") == std::string::npos) {
      found = true;
      EXPECT_NE(line.find(" 1.000"), std::string::npos) << line;
    }
  EXPECT_TRUE(found) << log;
}

TEST(BenchDrawVariants, AStaleEditStopsWithAMessage) {
  // A copy of shaders/ whose light loop no longer reads LIGHT_COUNT.
  const fs::path dir = runtime_test::scratch() / "stale_shaders";
  fs::remove_all(dir);
  fs::copy(fs::path(WTEX_SOURCE_DIR) / "shaders", dir, fs::copy_options::recursive);
  std::ifstream in(dir / "shade.frag");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const size_t at = text.find("i < LIGHT_COUNT;");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 16, "i < 1u;");
  std::ofstream(dir / "shade.frag") << text;
  std::string log;
  EXPECT_EQ(runtime_test::run(bench() + " --shader-dir " + dir.string(), &log), 1) << log;
  EXPECT_NE(log.find("'i < LIGHT_COUNT;' is not in shaders/shade.frag"), std::string::npos) << log;
  EXPECT_NE(log.find("light loop bound read from the uniform buffer"), std::string::npos) << log;
}

}  // namespace
