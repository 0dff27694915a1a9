// Saving raw frames while capturing (see recording_source.h).
#include "capture/recording_source.h"

#include <linux/videodev2.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/core/atomic_file.h"

namespace wtex::capture {

Result<AppliedControls> RecordingSource::apply_controls(const ControlRequest& request) {
  auto applied = inner_.apply_controls(request);
  if (applied) {
    controls_ = nlohmann::json::object();
    if (applied->exposure_seconds) controls_["exposure_us"] = std::llround(*applied->exposure_seconds * 1e6);
    for (const AppliedControl& c : applied->controls)
      if (c.name == "gain") controls_["gain"] = c.applied;
  }
  return applied;
}

Result<std::vector<uint8_t>> RecordingSource::next_frame() {
  auto f = inner_.next_frame();
  if (!f) return f;
  if (index_.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) return make_error(ErrorCode::Io, dir_.string() + ": cannot create the recording folder: " + ec.message());
  }
  char name[64];
  std::snprintf(name, sizeof name, "frame_%06zu.%s", index_.size(),
                inner_.format().fourcc == V4L2_PIX_FMT_MJPEG ? "mjpg" : "yuyv");
  WTEX_TRY(write_file_atomic(dir_ / name, f->data(), f->size()));
  index_.push_back({name, shot_, true, {}});
  return f;
}

Status RecordingSource::finish() {
  nlohmann::json list = nlohmann::json::array();
  for (const RecordedFrame& r : index_) {
    nlohmann::json e = {{"file", r.file}};
    if (r.label.dark)
      e["dark"] = true;
    else {
      e["view"] = r.label.view;
      e["polarizer_deg"] = r.label.polarizer_deg;
    }
    list.push_back(e);
  }
  nlohmann::json j = {{"schema", {{"name", "wavetex-raw-recording"}, {"version", 1}}},
                      {"format", format_to_json(inner_.format())},
                      {"source", inner_.describe()},
                      {"frames", list}};
  if (!controls_.is_null() && !controls_.empty()) j["controls"] = controls_;
  return write_file_atomic(dir_ / "recording.json", j.dump(2) + "\n");
}

}  // namespace wtex::capture
