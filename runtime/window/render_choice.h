// What the window shows: one of the shader's render modes, or the error heat
// map of the nearest captured view (computed on the CPU, not a shader mode).
#pragma once

#include <optional>
#include <string>

#include "runtime/cpu_reference_renderer.h"

namespace wtex::runtime::window {

enum class DisplayMode { Full, Model, Residual, Diffuse, Specular, Error };
inline constexpr const char* kDisplayModeNames[] = {"full", "model", "residual", "diffuse", "specular", "error"};

std::optional<DisplayMode> parse_display_mode(const std::string& name);
const char* display_mode_name(DisplayMode m);
// The shader mode a display mode draws with (the heat map compares Full).
RenderMode shader_mode(DisplayMode m);

}  // namespace wtex::runtime::window
