// --record-raw DIR: a FrameSource wrapper that saves every raw frame it
// passes on (discarded ones included, so a replay with the same settings
// discards and averages the same frames) with the shot it belongs to, and
// writes DIR/recording.json at finish(). The recording replays through
// ReplaySource.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "capture/frame_source.h"
#include "capture/replay_source.h"

namespace wtex::capture {

class RecordingSource final : public FrameSource {
 public:
  RecordingSource(FrameSource& inner, std::filesystem::path dir) : inner_(inner), dir_(std::move(dir)) {}

  const FrameFormat& format() const override { return inner_.format(); }
  nlohmann::json describe() const override { return inner_.describe(); }
  Result<AppliedControls> apply_controls(const ControlRequest& request) override;
  void set_shot(const ShotLabel& shot) override {
    shot_ = shot;
    inner_.set_shot(shot);
  }
  Result<std::vector<uint8_t>> next_frame() override;
  // Writes recording.json listing the frames saved so far.
  Status finish();

 private:
  FrameSource& inner_;
  std::filesystem::path dir_;
  ShotLabel shot_;
  nlohmann::json controls_;
  std::vector<RecordedFrame> index_;  // bytes left empty: already on disk
};

}  // namespace wtex::capture
