// The frame-source seam: where raw frames come from. The V4L2 device
// (v4l2_source.h) and the replay of a recording (replay_source.h) implement
// it; everything after it (decoding, linearization, averaging, dark
// subtraction, writing) is the same code for both.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "capture/frame_format.h"
#include "common/core/result.h"

namespace wtex::capture {

// What the operator has set up for the next frames. A camera sees it
// physically; a replay uses it to pick the recorded frames of that shot.
struct ShotLabel {
  bool dark = false;         // lens covered: the dark frame
  int view = -1;             // turntable step (lit shots)
  double turntable_deg = 0;  // its angle
  double polarizer_deg = 0;
};

// Radiometric controls to apply. Unset values leave the control alone.
struct ControlRequest {
  bool manual_exposure = true;              // auto exposure, auto gain and auto white balance off
  std::optional<int64_t> exposure_us;       // exposure time in microseconds
  std::optional<int64_t> gain;              // sensor gain in the driver's units
};

// One control as the device reports it after setting it (read back).
struct AppliedControl {
  std::string name;                  // "exposure_time_absolute", "gain", ...
  uint32_t id = 0;                   // V4L2 control id (0 for a replay)
  std::optional<int64_t> requested;  // what was asked, if anything
  int64_t applied = 0;               // what the driver holds now
  std::string unit;                  // "100 us", "driver units", "menu", "bool"
};

struct AppliedControls {
  std::vector<AppliedControl> controls;
  // Exposure time actually applied, seconds; nullopt when the source has no
  // exposure control (the session then records a relative exposure of 1).
  std::optional<double> exposure_seconds;
  std::vector<std::string> warnings;  // e.g. "driver rounded exposure 1000 us to 1100 us"
};

nlohmann::json applied_controls_to_json(const AppliedControls& c);

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The negotiated format (fixed for the stream's lifetime).
  virtual const FrameFormat& format() const = 0;
  // Device / recording identity for the session record.
  virtual nlohmann::json describe() const = 0;
  // Applies the radiometric controls and reads back what the driver holds.
  // Frames after this call may still have been exposed with the old
  // settings: the caller discards some (settings latch late).
  virtual Result<AppliedControls> apply_controls(const ControlRequest& request) = 0;
  // The scene is now set up for `shot` (see ShotLabel).
  virtual void set_shot(const ShotLabel& shot) { (void)shot; }
  // Blocks until the next frame and returns its bytes (bytesused of the
  // buffer). InvalidData for a frame the driver flagged as damaged, which the
  // caller may skip; Io for a dead stream, timeout or interruption.
  virtual Result<std::vector<uint8_t>> next_frame() = 0;
};

}  // namespace wtex::capture
