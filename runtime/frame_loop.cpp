#include "runtime/frame_loop.h"

#include <chrono>

namespace wtex::runtime {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
}  // namespace

Status run_frame_loop(FrameSource& source, Presenter& presenter) {
  for (uint32_t index = 0;;) {
    auto go = source.keep_going();
    if (!go) return go.error();
    if (!go.value()) return ok_status();
    auto ready = presenter.begin_frame();
    if (!ready) return ready.error();
    if (!ready.value()) {
      source.idle();
      continue;
    }
    auto plan = source.plan_frame();
    if (!plan) return plan.error();
    if (!plan.value()) return ok_status();
    const FramePlan& p = *plan.value();
    if (p.viewer && p.view) {
      const auto start = Clock::now();
      const Result<FrameTimings> t = p.viewer->render(*p.view, p.resolution_scale);
      WTEX_TRY(source.rendered(t, ms_since(start)));
    }
    auto frame = source.compose_frame();
    if (!frame) return frame.error();
    frame->index = index++;
    const auto start = Clock::now();
    const Result<bool> shown = presenter.present(frame.value());
    WTEX_TRY(source.presented(shown, ms_since(start)));
  }
}

}  // namespace wtex::runtime
