// Shared helpers of the encoder tests: a small simulated session (a sphere
// on a turntable, known material) made once per test binary.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tests/support/program_runner.h"
#include "tests/support/sphere_scene.h"

namespace encode_test {

namespace fs = std::filesystem;

inline fs::path bin(const std::string& tool) { return wtex_test::program(tool); }

inline fs::path scratch_root() { return wtex_test::process_scratch("wtex_encode_test"); }

inline int run(const std::string& cmd, std::string* output = nullptr) {
  return wtex_test::run_program(cmd, scratch_root(), output);
}

// A Lambert + Torrance–Sparrow (eq. 13) sphere with a checker albedo, 36
// turntable views at 10°, 160×160, light beside the camera, no effects.
inline nlohmann::json sphere_scene(double ks = 0.4, double sigma = 0.15) {
  return wtex_test::sphere_scene_json({}, ks, sigma);
}

// Simulates `scene` into <scratch>/<name>/session (once per process).
inline fs::path simulated_session(const std::string& name, const nlohmann::json& scene) {
  const fs::path dir = scratch_root() / name;
  const fs::path session = dir / "session";
  if (fs::exists(session / "session.json")) return session;
  fs::create_directories(dir);
  std::ofstream(dir / "scene.json") << scene.dump(2);
  std::string out;
  if (run(bin("wtex-simulate").string() + " " + (dir / "scene.json").string() + " -o " + session.string() + " --quiet",
          &out) != 0)
    throw std::runtime_error("wtex-simulate failed: " + out);
  return session;
}

inline nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace encode_test
