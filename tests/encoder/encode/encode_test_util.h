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
  nlohmann::json s = {
      {"schema", {{"name", "wavetex-scene"}, {"version", 1}}},
      {"mesh", {{"primitive", "sphere"}, {"radius", 1.0}, {"rings", 10}, {"segments", 20}}},
      {"camera", {{"width", 160}, {"height", 160}, {"fov_y_deg", 40}}},
      {"rig",
       {{"type", "turntable"},
        {"view", {{"eye", {0, 0, 4}}, {"target", {0, 0, 0}}, {"up", {0, 1, 0}}}},
        {"steps", 36},
        {"step_deg", 10},
        {"axis", {0, 1, 0}}}},
      {"lights", {{{"position", {1.0, -1.0, 0.0}}, {"frame", "camera"}, {"intensity", {1.0, 1.0, 1.0}}}}},
      {"polarizer", {{"angles_deg", {0, 90}}}},
      {"material",
       {{"diffuse", {{"model", "lambert"}}},
        {"albedo", {{"source", "procedural"}, {"pattern", "checker"}, {"color_a", {0.7, 0.5, 0.3}},
                    {"color_b", {0.3, 0.4, 0.6}}, {"scale", 2.0}}},
        {"specular", {{"model", "torrance-sparrow"}, {"ks", {ks, ks, ks}}, {"sigma", sigma}}}}},
      {"effects", nlohmann::json::object()}};
  return s;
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
