// Playing and writing raw-frame recordings (see replay_source.h).
#include "capture/replay_source.h"

#include <cmath>
#include <cstdio>

#include "common/core/atomic_file.h"

namespace wtex::capture {

namespace fs = std::filesystem;

namespace {

constexpr const char* kRecordingFile = "recording.json";

bool same_angle(double a, double b) { return std::fabs(a - b) < 1e-6; }

std::string shot_key(const ShotLabel& s) {
  if (s.dark) return "dark";
  char buf[64];
  std::snprintf(buf, sizeof buf, "view %d, polarizer %g deg", s.view, s.polarizer_deg);
  return buf;
}

}  // namespace

Result<std::unique_ptr<ReplaySource>> ReplaySource::open(const fs::path& dir) {
  const std::string what = (dir / kRecordingFile).string();
  auto text = read_file(dir / kRecordingFile, 16u << 20);
  if (!text) return text.error();
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  auto bad = [&](const std::string& m) { return make_error(ErrorCode::InvalidData, what + ": " + m); };
  if (!j.is_object()) return bad("not a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "schema" && it.key() != "format" && it.key() != "controls" && it.key() != "source" &&
        it.key() != "frames")
      return bad(it.key() + ": unknown field");
  const nlohmann::json schema = {{"name", "wavetex-raw-recording"}, {"version", 1}};
  if (!j.contains("schema") || j["schema"] != schema)
    return make_error(ErrorCode::BadMagic, what + ": schema must be {\"name\": \"wavetex-raw-recording\", \"version\": 1}");
  std::unique_ptr<ReplaySource> src(new ReplaySource());
  src->dir_ = dir;
  if (!j.contains("format")) return bad("format: required");
  auto f = format_from_json(j["format"], what);
  if (!f) return f.error();
  src->format_ = *f;
  // An unsupported pixel format is reported here, before any frame is read.
  WTEX_TRY(check_frame_format(src->format_, what));
  if (j.contains("controls")) {
    const nlohmann::json& c = j["controls"];
    if (!c.is_object()) return bad("controls: expected an object");
    for (auto it = c.begin(); it != c.end(); ++it) {
      if (it.key() != "exposure_us" && it.key() != "gain") return bad("controls." + it.key() + ": unknown field");
      if (!it.value().is_number_integer()) return bad("controls." + it.key() + ": expected an integer");
    }
    if (c.contains("exposure_us")) {
      src->exposure_us_ = c["exposure_us"].get<int64_t>();
      if (*src->exposure_us_ <= 0) return bad("controls.exposure_us: must be > 0");
    }
    if (c.contains("gain")) src->gain_ = c["gain"].get<int64_t>();
  }
  if (j.contains("source")) src->source_ = j["source"];
  if (!j.contains("frames") || !j["frames"].is_array() || j["frames"].empty()) return bad("frames: required non-empty array");
  for (size_t i = 0; i < j["frames"].size(); ++i) {
    const nlohmann::json& e = j["frames"][i];
    const std::string p = "frames[" + std::to_string(i) + "]";
    if (!e.is_object()) return bad(p + ": expected an object");
    for (auto it = e.begin(); it != e.end(); ++it)
      if (it.key() != "file" && it.key() != "dark" && it.key() != "view" && it.key() != "polarizer_deg")
        return bad(p + "." + it.key() + ": unknown field");
    Frame fr;
    if (!e.contains("file") || !e["file"].is_string()) return bad(p + ".file: required string");
    fr.file = e["file"].get<std::string>();
    const fs::path rel(fr.file);
    if (rel.is_absolute() || fr.file.find("..") != std::string::npos)
      return bad(p + ".file: must be a relative path inside the recording");
    if (e.contains("dark")) {
      if (!e["dark"].is_boolean()) return bad(p + ".dark: expected a boolean");
      fr.dark = e["dark"].get<bool>();
    }
    if (e.contains("view")) {
      if (!e["view"].is_number_integer()) return bad(p + ".view: expected an integer");
      fr.view = e["view"].get<int>();
    }
    if (e.contains("polarizer_deg")) {
      if (!e["polarizer_deg"].is_number()) return bad(p + ".polarizer_deg: expected a number");
      fr.polarizer_deg = e["polarizer_deg"].get<double>();
    }
    if (fr.dark && (fr.view || fr.polarizer_deg)) return bad(p + ": a dark frame has no view or polarizer angle");
    auto bytes = read_file(dir / rel, src->format_.sizeimage);
    if (!bytes) {
      if (bytes.error().code() == ErrorCode::LimitExceeded)
        return bad(p + ": '" + fr.file + "' is larger than sizeimage " + std::to_string(src->format_.sizeimage) +
                   " (a driver buffer cannot hold it)");
      return bytes.error();
    }
    fr.bytes.assign(bytes->begin(), bytes->end());
    src->frames_.push_back(std::move(fr));
  }
  return src;
}

nlohmann::json ReplaySource::describe() const {
  nlohmann::json j = {{"kind", "replay"}, {"recording", dir_.string()}, {"frames", frames_.size()}};
  if (!source_.is_null()) j["recorded_from"] = source_;
  return j;
}

Result<AppliedControls> ReplaySource::apply_controls(const ControlRequest& request) {
  AppliedControls out;
  auto apply = [&](const char* name, const std::optional<int64_t>& requested, const std::optional<int64_t>& recorded,
                   const char* unit) -> std::optional<int64_t> {
    const std::optional<int64_t> applied = recorded ? recorded : requested;
    if (!applied) return std::nullopt;
    out.controls.push_back({name, 0, requested, *applied, unit});
    if (requested && *requested != *applied)
      out.warnings.push_back(std::string(name) + ": asked for " + std::to_string(*requested) +
                             ", the recording was made with " + std::to_string(*applied));
    return applied;
  };
  if (auto e = apply("exposure_us", request.exposure_us, exposure_us_, "us")) out.exposure_seconds = *e * 1e-6;
  apply("gain", request.gain, gain_, "driver units");
  return out;
}

Result<std::vector<uint8_t>> ReplaySource::next_frame() {
  std::vector<const Frame*> labelled, any;
  for (const Frame& f : frames_) {
    const bool unlabelled = !f.dark && !f.view && !f.polarizer_deg;
    if (unlabelled) {
      if (!shot_.dark) any.push_back(&f);
    } else if (shot_.dark ? f.dark
                          : (!f.dark && (!f.view || *f.view == shot_.view) &&
                             (!f.polarizer_deg || same_angle(*f.polarizer_deg, shot_.polarizer_deg)))) {
      labelled.push_back(&f);
    }
  }
  const std::vector<const Frame*>& pool = labelled.empty() ? any : labelled;
  if (pool.empty())
    return make_error(ErrorCode::NotFound,
                      (dir_ / kRecordingFile).string() + ": no recorded frame for " + shot_key(shot_));
  size_t& n = cursor_[shot_key(shot_)];
  const Frame* f = pool[n % pool.size()];
  ++n;
  ++delivered_;
  return f->bytes;
}

Status write_recording(const fs::path& dir, const FrameFormat& format, const std::vector<RecordedFrame>& frames,
                       const nlohmann::json& controls, const nlohmann::json& source) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return make_error(ErrorCode::Io, dir.string() + ": cannot create folder: " + ec.message());
  nlohmann::json list = nlohmann::json::array();
  for (const RecordedFrame& f : frames) {
    WTEX_TRY(write_file_atomic(dir / f.file, f.bytes.data(), f.bytes.size()));
    nlohmann::json e = {{"file", f.file}};
    if (f.labelled) {
      if (f.label.dark) {
        e["dark"] = true;
      } else {
        if (f.label.view >= 0) e["view"] = f.label.view;  // view -1: the frame serves every view
        e["polarizer_deg"] = f.label.polarizer_deg;
      }
    }
    list.push_back(e);
  }
  nlohmann::json j = {{"schema", {{"name", "wavetex-raw-recording"}, {"version", 1}}},
                      {"format", format_to_json(format)},
                      {"frames", list}};
  if (!controls.is_null() && !controls.empty()) j["controls"] = controls;
  if (!source.is_null()) j["source"] = source;
  return write_file_atomic(dir / kRecordingFile, j.dump(2) + "\n");
}

}  // namespace wtex::capture
