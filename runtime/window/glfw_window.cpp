#include "runtime/window/glfw_window.h"

#include <cstdlib>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace wtex::runtime::window {

namespace {
std::string last_glfw_error;
void on_glfw_error(int code, const char* text) {
  last_glfw_error = "GLFW error " + std::to_string(code) + ": " + (text ? text : "?");
}
}  // namespace

struct GlfwCallbacks {
  static GlfwWindow* self(GLFWwindow* w) { return static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w)); }
  static void scroll(GLFWwindow* w, double, double dy) { self(w)->events_.scroll += dy; }
  static void key(GLFWwindow* w, int key, int, int action, int mods) {
    if (action != GLFW_PRESS) return;
    self(w)->events_.keys.push_back(key);
    self(w)->events_.key_mods.push_back(mods);
  }
  static void button(GLFWwindow* w, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT || action != GLFW_PRESS) return;
    GlfwWindow* s = self(w);
    const double now = glfwGetTime();
    if (s->last_click_ >= 0 && now - s->last_click_ < 0.35) {
      s->events_.double_click = true;
      s->last_click_ = -1;
    } else {
      s->last_click_ = now;
    }
  }
  static void drop(GLFWwindow* w, int count, const char** paths) {
    for (int i = 0; i < count; ++i) self(w)->events_.dropped.emplace_back(paths[i]);
  }
};

bool display_available() {
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wl && *wl);
}

Result<std::unique_ptr<GlfwWindow>> GlfwWindow::create(const std::string& title, int width, int height) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit())
    return make_error(ErrorCode::Unsupported, "cannot open a window (" + last_glfw_error + ")");
  std::unique_ptr<GlfwWindow> w(new GlfwWindow());
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI: the window grows with the content scale
  w->window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!w->window_) return make_error(ErrorCode::Unsupported, "cannot create the window (" + last_glfw_error + ")");
  glfwSetWindowUserPointer(w->window_, w.get());
  glfwSetScrollCallback(w->window_, GlfwCallbacks::scroll);
  glfwSetKeyCallback(w->window_, GlfwCallbacks::key);
  glfwSetMouseButtonCallback(w->window_, GlfwCallbacks::button);
  glfwSetDropCallback(w->window_, GlfwCallbacks::drop);
  return w;
}

GlfwWindow::~GlfwWindow() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_); }

InputEvents GlfwWindow::take_events() {
  InputEvents e = std::move(events_);
  events_ = InputEvents{};
  return e;
}

float GlfwWindow::content_scale() const {
  float x = 1, y = 1;
  glfwGetWindowContentScale(window_, &x, &y);
  return x > 0 ? x : 1.0f;
}

void GlfwWindow::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

}  // namespace wtex::runtime::window
