// The scene file's "rig" object (docs/scene.md, "rig"): how views, lamps and
// sampling axes are laid out. Part of parse_scene(): the functions throw
// json_fields::FieldError, which parse_scene_json() turns into an error
// naming the scene file.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "simulate/scene.h"

namespace wtex::sim {

// Coordinates and distances beyond this are certainly a typo (the renderer
// works in single precision).
inline constexpr double kMaxSceneCoord = 1e6;
// The most values one sampling axis (views, lamps, grid angles) may have.
inline constexpr int kMaxAxisValues = 100000;

RigSpec parse_rig(const nlohmann::json& rig);

// The checks between the rig and the scene's lights: one light per image of
// a light-sweep or turntable-lights rig (also fills the turntable-lights
// default light_index axis), lights of explicit shots exist, exactly one
// light for texel-grid and dome rigs, lamps fixed in the lab on a
// turntable-lights rig.
void check_rig_lights(RigSpec& rig, const std::vector<LightSpec>& lights);

// True when `values` step evenly and n steps make exactly one turn (360°):
// such an angle axis wraps (periodic).
bool covers_full_turn(const std::vector<double>& values);

}  // namespace wtex::sim
