// What a simulation cost: rays per kind, BRDF evaluations per term and wall
// time per stage. Counters are atomics that worker chunks add their local
// totals to, so they are exact whatever the thread count.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace wtex::sim {

struct SimulateStats {
  std::atomic<uint64_t> primary_rays{0};
  std::atomic<uint64_t> shadow_rays{0};
  std::atomic<uint64_t> interreflection_rays{0};
  std::atomic<uint64_t> diffuse_evaluations{0};
  std::atomic<uint64_t> specular_evaluations{0};
  std::map<std::string, double> stage_seconds;  // main thread only
  uint64_t images = 0;
  uint64_t pixels = 0;
  double total_seconds = 0;
  int threads = 0;
  uint64_t seed = 0;

  void add_time(const std::string& stage, double seconds) { stage_seconds[stage] += seconds; }
  nlohmann::json to_json() const;
  // Multi-line human-readable summary.
  std::string summary() const;
};

// Adds the wall time of its lifetime to stats.stage_seconds[stage].
class StageTimer {
 public:
  StageTimer(SimulateStats& stats, std::string stage)
      : stats_(stats), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    stats_.add_time(stage_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  SimulateStats& stats_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace wtex::sim
