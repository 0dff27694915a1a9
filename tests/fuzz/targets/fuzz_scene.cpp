// Fuzz target: the simulator's scene parser (simulate/scene_parse.h,
// docs/scene.md), through parse_scene on a file so the size cap and JSON
// parse errors are reached as well. Every refusal names the file.
#include <cstddef>
#include <cstdint>

#include "simulate/scene_parse.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto path = wtex_fuzz::scratch_dir("wtex_fuzz_scene") / "scene.json";
  wtex_fuzz::write_bytes(path, data, size);
  auto scene = wtex::sim::parse_scene(path);
  if (!scene.ok()) wtex_fuzz::require_names(scene.error().message(), "scene.json");
  return 0;
}
