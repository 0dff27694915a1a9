// Shared helpers of the encoder tests: a small simulated session (a sphere
// on a turntable, known material) made once per test binary.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace encode_test {

namespace fs = std::filesystem;

inline fs::path bin(const std::string& tool) { return fs::path(WTEX_BINARY_DIR) / "bin" / tool; }

inline int run(const std::string& cmd, std::string* output = nullptr) {
  const fs::path log = fs::temp_directory_path() / ("wtex_encode_test_" + std::to_string(::getpid()) + ".log");
  const int rc = std::system((cmd + " > " + log.string() + " 2>&1").c_str());
  if (output) {
    std::ifstream in(log);
    *output = std::string(std::istreambuf_iterator<char>(in), {});
  }
  fs::remove(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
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

// Per-process scratch folder, removed when the test process exits (ctest
// runs each test in its own process, so nothing stale is ever reused).
inline fs::path scratch_root() {
  struct Root {
    fs::path path = fs::temp_directory_path() / ("wtex_encode_test_" + std::to_string(::getpid()));
    Root() { fs::create_directories(path); }
    ~Root() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static Root root;
  return root.path;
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
