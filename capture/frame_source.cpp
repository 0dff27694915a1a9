// Shared helpers of the frame-source seam.
#include "capture/frame_source.h"

namespace wtex::capture {

nlohmann::json applied_controls_to_json(const AppliedControls& c) {
  nlohmann::json list = nlohmann::json::array();
  for (const AppliedControl& a : c.controls) {
    nlohmann::json j = {{"name", a.name}, {"applied", a.applied}, {"unit", a.unit}};
    if (a.id) j["id"] = a.id;
    if (a.requested) j["requested"] = *a.requested;
    list.push_back(j);
  }
  nlohmann::json j = {{"controls", list}, {"warnings", c.warnings}};
  if (c.exposure_seconds) j["exposure_seconds"] = *c.exposure_seconds;
  return j;
}

}  // namespace wtex::capture
