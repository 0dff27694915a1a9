// Helpers of the wtex-capture program tests: a tiny scene that matches the
// 64x48 fixture recordings (a flat quad facing the camera, its calibration),
// running the real binary, and starting it in the background to interrupt.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/mesh/gltf_io.h"
#include "tests/support/program_runner.h"

namespace capture_tool {

namespace fs = std::filesystem;

inline fs::path scratch() { return wtex_test::process_scratch("wtex_capture_tool"); }
inline fs::path data(const std::string& kind) { return fs::path(WTEX_SOURCE_DIR) / "tests/data/capture" / kind; }

// A 2 x 1.5 quad in the z = 0 plane facing +z, 3 units in front of a 64x48
// camera (fx = fy = 60), lit by a lamp at the camera. Written once per process.
struct Scene {
  fs::path mesh, calibration;
};
inline Scene scene() {
  const fs::path dir = scratch() / "scene";
  Scene s{dir / "quad.gltf", dir / "calibration.json"};
  if (fs::exists(s.calibration)) return s;
  fs::create_directories(dir);
  wtex::Mesh m;
  m.positions = {{-1, -0.75f, 0}, {1, -0.75f, 0}, {1, 0.75f, 0}, {-1, 0.75f, 0}};
  m.normals.assign(4, {0, 0, 1});
  m.texcoords = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  m.indices = {0, 1, 2, 0, 2, 3};
  if (!wtex::write_gltf(m, s.mesh).ok()) throw std::runtime_error("cannot write the test mesh");
  std::ofstream(s.calibration) << R"({
    "schema": { "name": "wavetex-calibration", "version": 1 },
    "camera": {
      "intrinsics": { "fx": 60, "fy": 60, "cx": 32, "cy": 24, "width": 64, "height": 48 },
      "turntable": { "axis": [0, 1, 0], "centre": [0, 0, 0],
                     "base_pose": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 3], [0, 0, 0, 1]] } },
    "lights": [ { "position": [0, 0, 0], "frame": "camera", "intensity": [1, 1, 1] } ],
    "source": { "method": "made up for the test" } })";
  return s;
}

inline std::string capture_bin() { return wtex_test::program("wtex-capture").string(); }

// The arguments of a 3-view, 2-polarizer capture of `recording` into `out`.
inline std::vector<std::string> capture_args(const std::string& recording, const fs::path& out,
                                             const std::string& format, double advance) {
  const Scene s = scene();
  return {"-o", out.string(), "--calibration", s.calibration.string(), "--mesh", s.mesh.string(), "--replay",
          data(recording).string(), "--format", format, "--views", "3", "--step-deg", "10", "--polarizer", "0,90",
          "--average", "4", "--discard", "5", "--dark-frames", "2", "--exposure-us", "10000", "--auto-advance",
          std::to_string(advance)};
}

inline std::string join(const std::vector<std::string>& args) {
  std::string cmd = capture_bin();
  for (const std::string& a : args) cmd += " '" + a + "'";
  return cmd;
}

inline int run(const std::vector<std::string>& args, std::string* out) {
  return wtex_test::run_program(join(args), scratch(), out);
}

// Starts the program in the background with output into `log`.
inline pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(127);
    std::vector<char*> argv;
    std::string bin = capture_bin();
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Waits (at most 30 s) until the capture in progress of `out` has `shots` shots.
inline bool wait_for_shots(const fs::path& out, size_t shots) {
  const fs::path progress = out.parent_path() / ("." + out.filename().string() + ".capture") / "progress.json";
  for (int i = 0; i < 600; ++i) {
    std::ifstream in(progress);
    if (in) {
      const auto j = nlohmann::json::parse(in, nullptr, false);
      if (!j.is_discarded() && j.contains("shots") && j["shots"].size() >= shots) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace capture_tool
