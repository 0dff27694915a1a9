#include "runtime/window/reference_cache.h"

namespace wtex::runtime::window {

void ReferenceCache::collect(bool block) {
  if (!running_) return;
  auto& f = running_->second;
  if (!block && f.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  done_.insert_or_assign(running_->first, f.get());
  last_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count();
  running_.reset();
}

void ReferenceCache::wait() { collect(true); }

const Result<CpuRender>* ReferenceCache::get(const container::ContainerView& c, const ReferenceKey& key,
                                             const ViewSetup& setup) {
  collect(false);
  if (auto it = done_.find(key); it != done_.end()) return &it->second;
  if (running_) return nullptr;  // one at a time; asked again next frame
  started_ = std::chrono::steady_clock::now();
  running_.emplace(key, std::async(std::launch::async, [&c, setup] {
                     return render_cpu_reference(c, setup, RenderMode::Full, 1.0);
                   }));
  return nullptr;
}

}  // namespace wtex::runtime::window
