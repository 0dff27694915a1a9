// The calibration file of a capture (--calibration FILE.json): camera
// intrinsics, the turntable's axis and base pose, and the lights, measured
// before the capture. Format: docs/session.md, "Calibration files".
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/result.h"
#include "common/session/session.h"

namespace wtex::capture {

struct Calibration {
  Intrinsics intrinsics;
  Turntable turntable;  // angles_deg empty: the protocol supplies them
  std::vector<PointLight> lights;
  nlohmann::json source;  // the file's free-form "source" (null when absent)
  std::string file;
};

// Parses with the session reader's field rules (same names, types and
// errors as session.json's camera and lights), then checks what the
// capture needs: a turntable (not explicit poses), no angles_deg, a rigid
// base pose, at least one light. Errors name the file and the field.
Result<Calibration> load_calibration(const std::filesystem::path& path);
Result<Calibration> calibration_from_json(const nlohmann::json& j, const std::string& what);

}  // namespace wtex::capture
