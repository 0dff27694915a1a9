// The scene most tests simulate: a checker-albedo Lambert + Torrance-Sparrow
// (eq. 13) sphere on a turntable, light beside the camera, polarizers at 0
// and 90 degrees, no effects. Tests change what they need on the returned JSON.
#pragma once

#include <nlohmann/json.hpp>

namespace wtex_test {

struct SphereSceneSize {
  int pixels = 160;       // square image side
  int views = 36;         // turntable steps
  double step_deg = 10;   // turntable step
  int rings = 10, segments = 20;
};

inline nlohmann::json sphere_scene_json(const SphereSceneSize& z, double ks = 0.4, double sigma = 0.15) {
  return {{"schema", {{"name", "wavetex-scene"}, {"version", 1}}},
          {"mesh", {{"primitive", "sphere"}, {"radius", 1.0}, {"rings", z.rings}, {"segments", z.segments}}},
          {"camera", {{"width", z.pixels}, {"height", z.pixels}, {"fov_y_deg", 40}}},
          {"rig",
           {{"type", "turntable"},
            {"view", {{"eye", {0, 0, 4}}, {"target", {0, 0, 0}}, {"up", {0, 1, 0}}}},
            {"steps", z.views},
            {"step_deg", z.step_deg},
            {"axis", {0, 1, 0}}}},
          {"lights", {{{"position", {1.0, -1.0, 0.0}}, {"frame", "camera"}, {"intensity", {1.0, 1.0, 1.0}}}}},
          {"polarizer", {{"angles_deg", {0, 90}}}},
          {"material",
           {{"diffuse", {{"model", "lambert"}}},
            {"albedo", {{"source", "procedural"}, {"pattern", "checker"}, {"color_a", {0.7, 0.5, 0.3}},
                        {"color_b", {0.3, 0.4, 0.6}}, {"scale", 2.0}}},
            {"specular", {{"model", "torrance-sparrow"}, {"ks", {ks, ks, ks}}, {"sigma", sigma}}}}},
          {"effects", nlohmann::json::object()}};
}

}  // namespace wtex_test
