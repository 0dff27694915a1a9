#include "runtime/window/render_choice.h"

namespace wtex::runtime::window {

std::optional<DisplayMode> parse_display_mode(const std::string& name) {
  for (int i = 0; i < 6; ++i)
    if (name == kDisplayModeNames[i]) return static_cast<DisplayMode>(i);
  return std::nullopt;
}

const char* display_mode_name(DisplayMode m) { return kDisplayModeNames[static_cast<int>(m)]; }

RenderMode shader_mode(DisplayMode m) {
  switch (m) {
    case DisplayMode::Model: return RenderMode::Model;
    case DisplayMode::Residual: return RenderMode::Residual;
    case DisplayMode::Diffuse: return RenderMode::Diffuse;
    case DisplayMode::Specular: return RenderMode::Specular;
    default: return RenderMode::Full;
  }
}

}  // namespace wtex::runtime::window
