// A small simulated session for the robustness tests (a checker sphere on a
// turntable, 12 views of 48x48, two polarizer angles), simulated once per
// test process with the real wtex-simulate, and helpers to run the tools.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/robustness/support/child_process.h"
#include "tests/support/program_runner.h"
#include "tests/support/sphere_scene.h"

namespace wtex_robust {

inline fs::path scratch() { return wtex_test::process_scratch("wtex_robustness"); }
inline std::string tool(const std::string& name) { return wtex_test::program(name).string(); }

inline nlohmann::json small_scene() {
  wtex_test::SphereSceneSize z;
  z.pixels = 48;
  z.views = 12;
  z.step_deg = 30;
  z.rings = 8;
  z.segments = 16;
  return wtex_test::sphere_scene_json(z);
}

inline fs::path scene_file() {
  const fs::path p = scratch() / "scene.json";
  if (!fs::exists(p)) std::ofstream(p) << small_scene().dump(2);
  return p;
}

// The session, simulated on first use; every test copies it before damaging.
inline fs::path small_session() {
  const fs::path dir = scratch() / "session";
  if (fs::exists(dir / "session.json")) return dir;
  const auto r = run_child({tool("wtex-simulate"), scene_file().string(), "-o", dir.string(), "--quiet"},
                           scratch() / "simulate.log");
  if (!r.exited || r.exit_code != 0) throw std::runtime_error("wtex-simulate failed: " + r.output);
  return dir;
}

inline fs::path copy_of_session(const std::string& name) {
  const fs::path dst = scratch() / name;
  fs::remove_all(dst);
  fs::copy(small_session(), dst, fs::copy_options::recursive);
  return dst;
}

inline nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace wtex_robust
