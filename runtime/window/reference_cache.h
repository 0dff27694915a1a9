// The reference the window measures error against: the CPU reference render
// (runtime/cpu_reference_renderer.h) of a captured view at full budget —
// the container's own best reconstruction, independent of the GPU path.
// (The session's photographs are not used: the container does not record
// where its session lies.) Renders run on a worker thread so the window
// stays responsive; one is kept per (view, grid point, size).
#pragma once

#include <chrono>
#include <future>
#include <map>
#include <optional>
#include <tuple>

#include "runtime/cpu_reference_renderer.h"

namespace wtex::runtime::window {

struct ReferenceKey {
  uint32_t view = 0;
  int64_t grid_point = -1;  // -1: the grid point captured_view picks
  uint32_t width = 0, height = 0;
  auto operator<=>(const ReferenceKey&) const = default;
};

class ReferenceCache {
 public:
  ~ReferenceCache() { wait(); }
  // The finished reference, or null (and a render started) when not ready.
  // The container must stay alive until wait() or clear().
  const Result<CpuRender>* get(const container::ContainerView& c, const ReferenceKey& key, const ViewSetup& setup);
  bool busy() const { return running_.has_value(); }
  double last_ms() const { return last_ms_; }
  void wait();
  void clear() {
    wait();
    done_.clear();
  }

 private:
  void collect(bool block);
  std::map<ReferenceKey, Result<CpuRender>> done_;
  std::optional<std::pair<ReferenceKey, std::future<Result<CpuRender>>>> running_;
  std::chrono::steady_clock::time_point started_;
  double last_ms_ = 0;
};

}  // namespace wtex::runtime::window
