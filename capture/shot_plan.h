// The capture protocol's grid: `views` turntable steps of `step_deg` from
// `start_deg`, each shot at every polarizer angle. The order snakes through
// the polarizer angles (0, 90 at one view, 90, 0 at the next), so the
// operator turns the polarizer once per view instead of twice.
#pragma once

#include <string>
#include <vector>

namespace wtex::capture {

struct Shot {
  int view = 0;
  double turntable_deg = 0;
  int polarizer_index = 0;
  double polarizer_deg = 0;
  std::string file;  // "view_03_pol090.exr"
};

struct ProtocolSettings {
  int views = 36;
  double step_deg = 10;
  double start_deg = 0;
  std::vector<double> polarizer_deg = {0, 90};
};

std::vector<Shot> plan_shots(const ProtocolSettings& p);
// Turntable angle of each view (the session's turntable_deg axis values).
std::vector<double> view_angles(const ProtocolSettings& p);
// The grid closes on itself (views * step = 360): the turntable axis is periodic.
bool protocol_is_periodic(const ProtocolSettings& p);
// "40°" / "12.5°" for prompts.
std::string format_degrees(double deg);

}  // namespace wtex::capture
