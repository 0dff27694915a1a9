// Helpers for the simulator tests: scratch folders, scene JSON builders and
// running the wtex-simulate executable.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "simulate/scene_parse.h"
#include "simulate/simulate.h"

namespace wtex::sim::test {

namespace fs = std::filesystem;

// A fresh empty folder per test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("wtex_sim_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& s) const { return path_ / s; }

 private:
  fs::path path_;
};

inline std::string duck_path() { return std::string(WTEX_SOURCE_DIR) + "/assets/meshes/Duck.gltf"; }
inline std::string scenes_dir() { return std::string(WTEX_SOURCE_DIR) + "/assets/scenes"; }

// A small valid turntable scene of a sphere: callers edit fields.
inline nlohmann::json small_sphere_scene() {
  return nlohmann::json::parse(R"({
    "schema": {"name": "wavetex-scene", "version": 1},
    "mesh": {"primitive": "sphere", "radius": 1.0, "rings": 32, "segments": 64},
    "camera": {"width": 48, "height": 32, "fov_y_deg": 40},
    "rig": {"type": "turntable", "view": {"eye": [0, 0.5, 4], "target": [0, 0, 0]}, "steps": 3, "step_deg": 30},
    "lights": [{"position": [-1, -1, 0], "frame": "camera", "intensity": [1, 1, 1]}],
    "polarizer": {"angles_deg": [0, 90]},
    "material": {
      "diffuse": {"model": "lambert"},
      "albedo": {"source": "procedural", "pattern": "checker", "color_a": [0.8, 0.6, 0.4], "color_b": [0.2, 0.3, 0.4], "scale": 4},
      "specular": {"model": "none"}
    }
  })");
}

inline fs::path write_scene(const fs::path& dir, const std::string& name, const nlohmann::json& j) {
  const fs::path p = dir / name;
  std::ofstream(p) << j.dump(2);
  return p;
}

// Parses and simulates; fails the test on error.
inline void simulate_ok(const fs::path& scene_file, const fs::path& out, SimulateStats& stats, uint64_t seed = 1,
                        int threads = 2) {
  auto scene = parse_scene(scene_file);
  ASSERT_TRUE(scene.ok()) << scene.error().message();
  SimulateOptions o;
  o.out_dir = out;
  o.seed = seed;
  o.threads = threads;
  o.quiet = true;
  const Status st = simulate(scene.value(), o, stats);
  ASSERT_TRUE(st.ok()) << st.error().message();
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout + stderr
};

inline CommandResult run_simulator(const std::string& args) {
  const std::string cmd = std::string(WTEX_BINARY_DIR) + "/bin/wtex-simulate " + args + " 2>&1";
  CommandResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace wtex::sim::test
