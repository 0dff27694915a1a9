// Shot order and file names (see shot_plan.h).
#include "capture/shot_plan.h"

#include <cmath>
#include <cstdio>

namespace wtex::capture {

namespace {

std::string angle_token(double deg) {
  char buf[32];
  if (std::fabs(deg - std::round(deg)) < 1e-9) {
    std::snprintf(buf, sizeof buf, "%03ld", std::lround(deg));
  } else {
    std::snprintf(buf, sizeof buf, "%06.2f", deg);
    for (char* c = buf; *c; ++c)
      if (*c == '.') *c = 'p';
  }
  return buf;
}

}  // namespace

std::vector<double> view_angles(const ProtocolSettings& p) {
  std::vector<double> a;
  for (int v = 0; v < p.views; ++v) a.push_back(p.start_deg + v * p.step_deg);
  return a;
}

bool protocol_is_periodic(const ProtocolSettings& p) { return std::fabs(p.views * p.step_deg - 360.0) < 1e-6; }

std::vector<Shot> plan_shots(const ProtocolSettings& p) {
  std::vector<Shot> shots;
  const std::vector<double> angles = view_angles(p);
  const int digits = p.views > 100 ? static_cast<int>(std::to_string(p.views - 1).size()) : 2;
  const int n = static_cast<int>(p.polarizer_deg.size());
  for (int v = 0; v < p.views; ++v) {
    for (int k = 0; k < n; ++k) {
      const int pi = (v % 2 == 0) ? k : n - 1 - k;
      Shot s;
      s.view = v;
      s.turntable_deg = angles[static_cast<size_t>(v)];
      s.polarizer_index = pi;
      s.polarizer_deg = p.polarizer_deg[static_cast<size_t>(pi)];
      char buf[64];
      std::snprintf(buf, sizeof buf, "view_%0*d_pol%s.exr", digits, v, angle_token(s.polarizer_deg).c_str());
      s.file = buf;
      shots.push_back(s);
    }
  }
  return shots;
}

std::string format_degrees(double deg) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g°", deg);
  return buf;
}

}  // namespace wtex::capture
