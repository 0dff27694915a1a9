// wtex-view without --headless: the interactive window. It creates the
// Vulkan context and the WindowPresenter once, opens each container (the
// first, then every dropped or scripted one) as a runtime::Viewer on that
// context, as --headless does (decode and shading are shared), and runs
// the same frame loop (runtime/frame_loop.h) as the window's FrameSource,
// adding the camera controls, the Dear ImGui overlay and --script playback.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "runtime/viewer.h"
#include "runtime/window/render_choice.h"

namespace wtex::runtime::window {

struct WindowAppOptions {
  std::filesystem::path container;
  ContextOptions context;  // validation, device
  DisplayMode mode = DisplayMode::Full;
  double budget = 1.0;
  uint32_t width = 0, height = 0;        // window size in screen units; 0: the capture's, capped at 1280x960
  std::optional<uint32_t> view_index;    // start exactly at this captured view (default: view 0)
  bool vsync = true;
  bool cull_back_faces = true;  // ViewerOptions::cull_back_faces (--no-cull)
  DecodePrecision precision = DecodePrecision::Fp32;  // ViewerOptions::precision (--precision)
  FrameFormat frame_format = FrameFormat::Half;       // ViewerOptions::frame_format (--frame-format)
  std::optional<std::filesystem::path> script;
  // The first container's capture session: the ratio's raw bytes
  // (runtime/window/session_ratio.h), counted on a worker thread.
  std::optional<std::filesystem::path> session;
  std::string timings;  // JSON of the frame figures at exit
  // The frame-time governor's target while the view moves
  // (runtime/frame_governor.h); 0 turns it off.
  double frame_budget_ms = 16.0;
};

// Runs until the window closes or the script quits. Returns the exit status:
// 1 after printing "wtex-view: ..." for a startup failure (no display, bad
// container, no Vulkan, bad script) or when validation reported faults.
int run_window_app(const WindowAppOptions& options);

}  // namespace wtex::runtime::window
