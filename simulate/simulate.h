// wtex-simulate's engine: renders every exposure of a scene and writes a
// capture session (docs/session.md) that looks exactly like a real capture,
// plus ground truth and simulate_stats.json. Nothing appears at the target
// folder unless the whole session was written (SessionWriter).
#pragma once

#include <cstdint>
#include <filesystem>

#include "common/core/result.h"
#include "simulate/scene.h"
#include "simulate/stats.h"

namespace wtex::sim {

inline constexpr const char* kStatsFileName = "simulate_stats.json";
inline constexpr const char* kSessionMeshFile = "mesh.gltf";

struct SimulateOptions {
  std::filesystem::path out_dir;
  uint64_t seed = 1;
  int threads = 0;  // <= 0: wtex::default_thread_count()
  bool quiet = false;
  bool overwrite = false;  // replace an existing session folder
};

// Fills `stats` (also written to <out_dir>/simulate_stats.json).
Status simulate(const Scene& scene, const SimulateOptions& options, SimulateStats& stats);

// Relative file name of shot `shot`, polarizer `pol` ("images/shot_0003_p1.exr").
std::string image_file_name(size_t shot, size_t pol, int bit_depth);

}  // namespace wtex::sim
