// Byte identity of every method's container on small scenes: a change to
// the pipeline's structure must reproduce golden_containers.json bit for
// bit. (The digests were first written by the encoder before its methods
// became objects over named stages, which reproduced them; they were
// rewritten once since, when the metadata gained each axis's role.)
//
// Regenerate (only for a change that is meant to alter the bytes, saying so
// in its commit): WTEX_WRITE_GOLDEN=1 ctest -R ContainerIdentity, which
// rewrites the file in the source tree and fails the test.
#include <gtest/gtest.h>

#include <xxhash.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/program_runner.h"

namespace {

namespace fs = std::filesystem;

fs::path scratch() { return wtex_test::process_scratch("wtex_identity_test"); }
fs::path golden_path() { return fs::path(WTEX_SOURCE_DIR) / "tests/encoder/methods/golden_containers.json"; }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// fish.json at a quarter of the pixels and a third of the views: the same
// mesh, lobe, roughness map, shadows and noise, on a 12-step turntable.
nlohmann::json small_fish() {
  const fs::path scenes = fs::path(WTEX_SOURCE_DIR) / "assets/scenes";
  nlohmann::json s = read_json(scenes / "fish.json");
  s["mesh"]["gltf"] = (scenes / s["mesh"]["gltf"].get<std::string>()).lexically_normal().string();
  s["camera"]["width"] = 320;
  s["camera"]["height"] = 240;
  s["rig"]["steps"] = 12;
  s["rig"]["step_deg"] = 30;
  return s;
}

// cloth.json with its light sweep over 9 of the 12 lamps, an open axis: the
// padding of non-periodic sampling axes is exercised.
nlohmann::json open_sweep_cloth() {
  nlohmann::json s = read_json(fs::path(WTEX_SOURCE_DIR) / "assets/scenes/cloth.json");
  s["rig"]["axis"]["count"] = 9;
  s["rig"]["axis"]["periodic"] = false;
  nlohmann::json lights = nlohmann::json::array();
  for (int i = 0; i < 9; ++i) lights.push_back(s["lights"][i]);
  s["lights"] = lights;
  s["camera"]["width"] = 128;
  s["camera"]["height"] = 128;
  s["mesh"]["segments"] = 8;
  return s;
}

// Simulates a scene into <scratch>/<name> once per process; returns the
// session folder's name relative to scratch() (the container records the
// session path, so every encode runs there with relative paths).
std::string session(const std::string& name, const nlohmann::json& scene) {
  const fs::path dir = scratch() / name;
  if (fs::exists(dir / "session.json")) return name;
  std::ofstream(scratch() / (name + ".json")) << scene.dump(2);
  std::string out;
  const std::string cmd = wtex_test::program("wtex-simulate").string() + " " + (scratch() / (name + ".json")).string() +
                          " -o " + dir.string() + " --quiet";
  if (wtex_test::run_program(cmd, scratch(), &out) != 0) throw std::runtime_error("wtex-simulate failed: " + out);
  return name;
}

std::string digest_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  char hex[33];
  std::snprintf(hex, sizeof hex, "%016llx%016llx", static_cast<unsigned long long>(h.high64),
                static_cast<unsigned long long>(h.low64));
  return std::string(hex) + ":" + std::to_string(bytes.size());
}

struct Case {
  std::string name, scene, flags;
};

std::vector<Case> cases() {
  // One case per method and budget solver (and the Mallat transform); the
  // cheap cloth scene carries the open-axis padding variants.
  const std::string fish = "-m 8";
  return {
      {"wavelet-texture-compact-ratio", "fish", fish + " --ratio 20"},
      {"wavelet-texture-compact-psnr", "fish", fish + " --psnr 30"},
      {"wavelet-texture-compact-coefficients", "fish", fish + " --coefficients 30000"},
      {"wavelet-texture-paper-ratio", "fish", fish + " --storage paper --ratio 1.3"},
      {"wavelet-texture-mallat", "fish", fish + " --ratio 20 --decomposition mallat"},
      {"model-only-compact-ratio", "fish", fish + " --method model-only --ratio 25"},
      {"model-only-paper", "fish", fish + " --method model-only --storage paper"},
      {"image-based-compact-ratio", "fish", fish + " --method image-based --ratio 10"},
      {"image-based-paper-coefficients", "fish", fish + " --method image-based --storage paper --coefficients 40000"},
      {"eigen-texture-ratio", "fish", fish + " --method eigen-texture --ratio 12"},
      {"eigen-texture-coefficients", "fish", fish + " --method eigen-texture --coefficients 3000"},
      {"jpeg2000-ratio", "fish", fish + " --method jpeg2000 --ratio 20"},
      {"cloth-open-axis-zero", "cloth", "-m 8 --ratio 8"},
      {"cloth-open-axis-smooth-paper", "cloth", "-m 8 --ratio 2 --padding smooth --storage paper"},
      {"cloth-open-axis-image-based", "cloth", "-m 8 --method image-based --ratio 8 --padding smooth"},
  };
}

TEST(ContainerIdentity, EveryMethodWritesTheGoldenBytes) {
  std::map<std::string, std::string> scene_dirs = {{"fish", session("fish", small_fish())},
                                                   {"cloth", session("cloth", open_sweep_cloth())}};
  nlohmann::json digests = nlohmann::json::object();
  for (const Case& c : cases()) {
    const std::string out = c.name + ".wtex";
    std::string log;
    // Two threads: the bytes must not depend on the thread count, and the
    // golden file was written with the default (all cores).
    const std::string cmd = "cd " + scratch().string() + " && " + wtex_test::program("wtex-encode").string() + " " +
                            scene_dirs.at(c.scene) + " -o " + out + " -q --threads 2 " + c.flags;
    ASSERT_EQ(wtex_test::run_program(cmd, scratch(), &log), 0) << c.name << ": " << log;
    digests[c.name] = digest_of(scratch() / out);
  }
  if (std::getenv("WTEX_WRITE_GOLDEN")) {
    std::ofstream(golden_path()) << digests.dump(2) << "\n";
    FAIL() << "wrote " << golden_path() << " (WTEX_WRITE_GOLDEN is set)";
  }
  ASSERT_TRUE(fs::exists(golden_path())) << golden_path();
  const nlohmann::json golden = read_json(golden_path());
  for (const Case& c : cases()) {
    ASSERT_TRUE(golden.contains(c.name)) << c.name << " is not in " << golden_path();
    EXPECT_EQ(digests[c.name], golden[c.name]) << c.name << ": the container's bytes changed";
  }
}

// The on-disk sample store (--sample-store disk) must give the in-memory
// cache's bytes: the same golden digests, on the cheap cloth scene with a
// residual method and a baseline, and the timings must say the disk was used.
TEST(ContainerIdentity, DiskSampleStoreWritesTheGoldenBytes) {
  const std::string cloth = session("cloth", open_sweep_cloth());
  ASSERT_TRUE(fs::exists(golden_path())) << golden_path();
  const nlohmann::json golden = read_json(golden_path());
  for (const Case& c : cases()) {
    if (c.scene != "cloth" || c.name == "cloth-open-axis-smooth-paper") continue;
    const std::string out = c.name + "-disk.wtex", timings = c.name + "-disk.json";
    std::string log;
    const std::string cmd = "cd " + scratch().string() + " && " + wtex_test::program("wtex-encode").string() + " " +
                            cloth + " -o " + out + " -q --threads 2 --sample-store disk --timings " + timings + " " +
                            c.flags;
    ASSERT_EQ(wtex_test::run_program(cmd, scratch(), &log), 0) << c.name << ": " << log;
    EXPECT_EQ(read_json(scratch() / timings)["sample_store"], "disk") << c.name;
    EXPECT_EQ(digest_of(scratch() / out), golden[c.name]) << c.name << ": the disk store changed the bytes";
  }
}

}  // namespace
