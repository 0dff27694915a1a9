// The capture protocol from the first control change to the finished
// session: controls, dark frame, every shot of the grid (skipping those a
// resumed capture already has), then the session assembled with
// SessionWriter and the in-progress folder removed.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "capture/calibration.h"
#include "capture/capture_folder.h"
#include "capture/frame_source.h"
#include "capture/operator_prompt.h"
#include "capture/response_curve.h"
#include "capture/shot_plan.h"
#include "common/mesh/mesh.h"

namespace wtex::capture {

struct CaptureJob {
  ProtocolSettings protocol;
  int average = 4;       // frames averaged per shot (--average)
  int discard = 5;       // frames dropped after a control change or an operator step (--discard)
  bool dark = true;      // capture and subtract a dark frame (--no-dark: off)
  int dark_frames = 16;  // frames averaged into the dark frame (--dark-frames)
  ControlRequest controls;
  Calibration calibration;
  Mesh mesh;
  std::filesystem::path target;  // the session folder to create
  bool overwrite = false;        // replace an existing session there
  bool quiet = false;            // no progress lines
  std::string source_id;         // "v4l2:/dev/video0" or "replay:DIR": part of the --resume fingerprint
};

// What a session would record about settings (the --resume fingerprint is
// capture_settings_json(job, format)).
nlohmann::json capture_settings_json(const CaptureJob& job, const FrameFormat& requested);

// Runs the protocol. `log` receives progress lines; `op` the operator's
// steps. Returns an error naming what failed; after an error or an
// interruption every finished image is kept in `folder` for --resume.
Status run_capture(FrameSource& source, CaptureFolder& folder, const CaptureJob& job, const ResponseCurve& response,
                   OperatorPrompt& op, std::FILE* log);

}  // namespace wtex::capture
