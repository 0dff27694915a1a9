// The GLFW window (no client API: Vulkan draws into it) and the input it
// collected since the last frame. The ImGui GLFW backend chains onto these
// callbacks, so both see every event.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/core/result.h"

struct GLFWwindow;

namespace wtex::runtime::window {

// DISPLAY or WAYLAND_DISPLAY is set (GLFW cannot open a window otherwise).
bool display_available();

struct InputEvents {
  double scroll = 0;                      // wheel steps
  std::vector<int> keys;                  // GLFW key codes pressed (not repeats)
  std::vector<int> key_mods;              // the modifier bits of each key press
  bool double_click = false;              // left button, within 0.35 s
  std::vector<std::filesystem::path> dropped;
};

class GlfwWindow {
 public:
  // Initialises GLFW; Unsupported naming the reason when no window can be made.
  static Result<std::unique_ptr<GlfwWindow>> create(const std::string& title, int width, int height);
  ~GlfwWindow();
  GLFWwindow* handle() const { return window_; }
  bool should_close() const;
  // Events since the last call (the callbacks fill them during polling).
  InputEvents take_events();
  // Content scale (HiDPI): 1 on a classic display.
  float content_scale() const;
  void set_title(const std::string& title);

 private:
  GlfwWindow() = default;
  GLFWwindow* window_ = nullptr;
  InputEvents events_;
  double last_click_ = -1;
  friend struct GlfwCallbacks;
};

}  // namespace wtex::runtime::window
