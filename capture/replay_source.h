// FrameSource that plays a recording of raw frames: the exact bytes a driver
// delivered (YUYV or MJPG buffers) plus the format it reported. Frames go
// through the same decoder as a live camera. Format of the recording folder
// (docs/capture.md, "Recordings"):
//
//   recording.json
//   { "schema": { "name": "wavetex-raw-recording", "version": 1 },
//     "format": { "fourcc": "YUYV", "width": 64, "height": 48,
//                 "bytesperline": 160, "sizeimage": 7680,
//                 "colorspace": "srgb", "ycbcr_enc": "601", "quantization": "lim-range" },
//     "controls": { "exposure_us": 10000, "gain": 0 },     optional: what was applied
//     "source": { ... },                                    optional provenance
//     "frames": [ { "file": "dark_0.yuyv", "dark": true },
//                 { "file": "v00_p000_0.yuyv", "view": 0, "polarizer_deg": 0 },
//                 { "file": "any.yuyv" } ] }
//
// For each shot the replay cycles through the frames labelled with it (the
// dark frames, or those of the shot's view and polarizer angle), falling back
// to unlabelled frames; a shot with neither is a NotFound error.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "capture/frame_source.h"

namespace wtex::capture {

class ReplaySource final : public FrameSource {
 public:
  // Reads recording.json and every frame file (each at most sizeimage bytes).
  static Result<std::unique_ptr<ReplaySource>> open(const std::filesystem::path& dir);

  const FrameFormat& format() const override { return format_; }
  nlohmann::json describe() const override;
  // Reports the recording's controls as applied (a replay cannot change the
  // exposure it was recorded with; a different request is a warning), or the
  // request itself when the recording states none.
  Result<AppliedControls> apply_controls(const ControlRequest& request) override;
  void set_shot(const ShotLabel& shot) override { shot_ = shot; }
  Result<std::vector<uint8_t>> next_frame() override;

  size_t frames_delivered() const { return delivered_; }

 private:
  struct Frame {
    std::string file;
    bool dark = false;
    std::optional<int> view;
    std::optional<double> polarizer_deg;
    std::vector<uint8_t> bytes;
  };
  std::filesystem::path dir_;
  FrameFormat format_;
  std::optional<int64_t> exposure_us_, gain_;
  nlohmann::json source_;
  std::vector<Frame> frames_;
  ShotLabel shot_;
  std::map<std::string, size_t> cursor_;  // per shot key: frames delivered so far
  size_t delivered_ = 0;
};

// Writes a recording folder (used by --record-raw and by the fixture
// generator): the frame files atomically, then recording.json.
struct RecordedFrame {
  std::string file;
  ShotLabel label;  // label.view < 0: the frame serves every view
  bool labelled = true;  // false: an unlabelled frame (any shot)
  std::vector<uint8_t> bytes;
};
Status write_recording(const std::filesystem::path& dir, const FrameFormat& format,
                       const std::vector<RecordedFrame>& frames, const nlohmann::json& controls,
                       const nlohmann::json& source);

}  // namespace wtex::capture
