// The capture protocol (see capture_run.h).
#include "capture/capture_run.h"

#include <chrono>
#include <cinttypes>
#include <ctime>

#include "capture/frame_averaging.h"
#include "capture/interrupt.h"
#include "common/image/exr_io.h"
#include "common/session/session_io.h"

namespace wtex::capture {

namespace fs = std::filesystem;

namespace {

constexpr const char* kDarkFile = "dark.exr";
constexpr const char* kMeshFile = "mesh.gltf";

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

nlohmann::json calibration_json(const Calibration& c) {
  // The session writer's own JSON form of the camera and lights, so the
  // fingerprint compares exactly what the session will contain.
  Session s;
  Camera cam;
  cam.intrinsics = c.intrinsics;
  cam.turntable = c.turntable;
  s.camera = cam;
  s.lights = c.lights;
  nlohmann::json j = session_to_json(s);
  return {{"camera", j["camera"]}, {"lights", j["lights"]}};
}

Error interrupted_error(const CaptureFolder& folder, size_t total) {
  return make_error(ErrorCode::Io, "interrupted after " + std::to_string(folder.shots_done()) + " of " +
                                       std::to_string(total) + " shots");
}

Status link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_hard_link(from, to, ec);
  if (!ec) return ok_status();
  // Another file system or no hard links there: copy instead.
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) return make_error(ErrorCode::Io, from.string() + ": cannot copy into the session: " + ec.message());
  return ok_status();
}

std::string instruction_for(const Shot& s, const Shot* previous, bool uncover) {
  std::string parts;
  auto add = [&](const std::string& p) { parts += (parts.empty() ? "" : "; ") + p; };
  if (uncover) add("uncover the lens");
  if (!previous || previous->view != s.view) add("rotate the turntable to " + format_degrees(s.turntable_deg));
  if (!previous || previous->polarizer_index != s.polarizer_index)
    add("set the polarizer to " + format_degrees(s.polarizer_deg));
  return parts;
}

Status assemble_session(const CaptureFolder& folder, const CaptureJob& job, const std::vector<Shot>& shots,
                        double exposure, const nlohmann::json& record) {
  Session s;
  s.kind = SessionKind::Image;
  s.mesh_file = kMeshFile;
  Camera cam;
  cam.intrinsics = job.calibration.intrinsics;
  Turntable t = job.calibration.turntable;
  t.angles_deg = view_angles(job.protocol);
  cam.turntable = t;
  s.camera = cam;
  s.lights = job.calibration.lights;
  s.axes = {{"turntable_deg", view_angles(job.protocol), protocol_is_periodic(job.protocol), "deg"}};
  std::vector<int> all_lights;
  for (size_t i = 0; i < s.lights.size(); ++i) all_lights.push_back(static_cast<int>(i));
  for (const Shot& shot : shots) {
    ImageEntry e;
    e.file = shot.file;
    e.indices = {shot.view};
    e.polarizer_deg = shot.polarizer_deg;
    e.exposure = exposure;
    e.view = shot.view;
    e.lights = all_lights;
    s.images.push_back(e);
  }
  s.calibration = record;

  SessionWriter::Options options;
  options.overwrite = job.overwrite;
  auto w = SessionWriter::begin(job.target, options);
  if (!w) return w.error();
  WTEX_TRY(w->write_mesh(kMeshFile, job.mesh));
  std::vector<std::string> files;
  for (const Shot& shot : shots) files.push_back(shot.file);
  if (job.dark) files.push_back(kDarkFile);
  for (const std::string& f : files) {
    auto to = w->path_for(f);
    if (!to) return to.error();
    WTEX_TRY(link_or_copy(folder.dir() / f, *to));
  }
  return w->finish(s);
}

}  // namespace

nlohmann::json capture_settings_json(const CaptureJob& job, const FrameFormat& requested) {
  return {{"source", job.source_id},
          {"format", {{"fourcc", fourcc_string(requested.fourcc)}, {"width", requested.width}, {"height", requested.height}}},
          {"views", job.protocol.views},
          {"step_deg", job.protocol.step_deg},
          {"start_deg", job.protocol.start_deg},
          {"polarizer_deg", job.protocol.polarizer_deg},
          {"average", job.average},
          {"discard", job.discard},
          {"dark", job.dark},
          {"dark_frames", job.dark ? job.dark_frames : 0},
          {"manual_exposure", job.controls.manual_exposure},
          {"exposure_us", job.controls.exposure_us ? nlohmann::json(*job.controls.exposure_us) : nlohmann::json()},
          {"gain", job.controls.gain ? nlohmann::json(*job.controls.gain) : nlohmann::json()},
          {"calibration", calibration_json(job.calibration)},
          {"mesh", {{"vertices", job.mesh.vertex_count()}, {"triangles", job.mesh.triangle_count()}}}};
}

Status run_capture(FrameSource& source, CaptureFolder& folder, const CaptureJob& job, const ResponseCurve& response,
                   OperatorPrompt& op, std::FILE* log) {
  const FrameFormat& fmt = source.format();
  const Intrinsics& k = job.calibration.intrinsics;
  if (fmt.width != k.width || fmt.height != k.height)
    return make_error(ErrorCode::InvalidArgument,
                      job.calibration.file + ": calibrated for " + std::to_string(k.width) + "x" +
                          std::to_string(k.height) + " but the frames are " + std::to_string(fmt.width) + "x" +
                          std::to_string(fmt.height) + " (calibrate at the capture size)");
  auto decoder = FrameDecoder::create(fmt);
  if (!decoder) return decoder.error();
  const std::vector<Shot> shots = plan_shots(job.protocol);
  const std::string started = utc_now();

  auto applied = source.apply_controls(job.controls);
  if (!applied) return applied.error();
  for (const std::string& w : applied->warnings) std::fprintf(log, "warning: %s\n", w.c_str());
  const nlohmann::json controls = applied_controls_to_json(*applied);
  if (folder.resumed() && folder.progress().contains("controls") &&
      folder.progress()["controls"]["controls"] != controls["controls"])
    return make_error(ErrorCode::InvalidArgument,
                      folder.dir().string() + ": the camera now holds other control values than when the capture "
                                              "was interrupted (was " + folder.progress()["controls"]["controls"].dump() +
                          ", now " + controls["controls"].dump() + "); use --restart");
  WTEX_TRY(folder.set("controls", controls));
  const double exposure = applied->exposure_seconds.value_or(1.0);
  if (!applied->exposure_seconds)
    std::fprintf(log, "warning: the exposure time is unknown; images are recorded with a relative exposure of 1\n");
  nlohmann::json resumes = folder.progress().value("resumes", nlohmann::json::array());
  if (folder.resumed()) {
    resumes.push_back(started);
    WTEX_TRY(folder.set("resumes", resumes));
  }

  // Frames right after the control change may still carry the old settings.
  int discard_now = job.discard;
  ImageF dark;
  const fs::path dark_path = folder.dir() / kDarkFile;
  std::error_code ec;
  bool uncover = false;
  if (job.dark) {
    if (folder.progress().contains("dark") && fs::is_regular_file(dark_path, ec)) {
      auto d = read_exr(dark_path);
      if (!d) return d.error();
      dark = std::move(*d);
    } else {
      WTEX_TRY(op.request("cover the lens for the dark frame"));
      ShotLabel label;
      label.dark = true;
      source.set_shot(label);
      auto avg = average_frames(source, *decoder, response, discard_now, job.dark_frames, "dark frame");
      if (!avg) return interrupted() ? interrupted_error(folder, shots.size()) : avg.error();
      dark = std::move(avg->image);
      WTEX_TRY(write_exr(dark, dark_path, ExrCompression::None));
      WTEX_TRY(folder.set("dark", {{"file", kDarkFile}, {"frames", avg->frames}, {"dropped", avg->dropped}}));
      if (!job.quiet) std::fprintf(log, "dark frame: %d frames averaged -> %s\n", avg->frames, kDarkFile);
      discard_now = job.discard;
    }
    uncover = true;
  }

  const Shot* previous = nullptr;
  size_t number = 0;
  for (const Shot& shot : shots) {
    ++number;
    if (folder.shot_done(shot.file)) continue;
    if (interrupted()) return interrupted_error(folder, shots.size());
    WTEX_TRY(op.request(instruction_for(shot, previous, uncover)));
    uncover = false;
    ShotLabel label;
    label.view = shot.view;
    label.turntable_deg = shot.turntable_deg;
    label.polarizer_deg = shot.polarizer_deg;
    source.set_shot(label);
    // The queued buffers were exposed before the operator's step: drop them too.
    auto avg = average_frames(source, *decoder, response, discard_now, job.average, shot.file);
    if (!avg) return interrupted() ? interrupted_error(folder, shots.size()) : avg.error();
    ImageF& img = avg->image;
    if (!dark.empty())
      for (size_t i = 0; i < img.data.size(); ++i) img.data[i] -= dark.data[i];
    WTEX_TRY(write_exr(img, folder.dir() / shot.file, ExrCompression::None));
    WTEX_TRY(folder.record_shot(shot.file, {{"frames", avg->frames},
                                            {"dropped", avg->dropped},
                                            {"clipped_pixels", avg->clipped_pixels},
                                            {"time", utc_now()}}));
    if (!job.quiet)
      std::fprintf(log, "[%zu/%zu] view %d (%s), polarizer %s: %d frames averaged%s -> %s\n", number, shots.size(),
                   shot.view, format_degrees(shot.turntable_deg).c_str(), format_degrees(shot.polarizer_deg).c_str(),
                   avg->frames, avg->dropped ? (", " + std::to_string(avg->dropped) + " damaged dropped").c_str() : "",
                   shot.file.c_str());
    if (avg->clipped_pixels > 0)
      std::fprintf(log, "warning: %s: %zu pixels at the top code (clipped): lower --exposure-us or --gain\n",
                   shot.file.c_str(), avg->clipped_pixels);
    previous = &shot;
  }

  nlohmann::json shot_stats = folder.progress()["shots"];
  nlohmann::json record = {
      {"source", "wtex-capture"},
      {"calibration_file", job.calibration.file},
      {"calibration_source", job.calibration.source},
      {"capture",
       {{"frame_source", source.describe()},
        {"format", format_to_json(fmt)},
        {"conversion",
         {{"ycbcr_matrix", ycbcr_matrix_name(decoder->encoding().matrix)},
          {"ycbcr_range", ycbcr_range_name(decoder->encoding().range)},
          {"reason", decoder->encoding().reason},
          {"chroma", "replicated over the pixels that share a sample"}}},
        {"linearization", response.describe()},
        {"controls", controls},
        {"exposure_seconds", exposure},
        {"average", job.average},
        {"discard", job.discard},
        {"dark", job.dark ? folder.progress()["dark"] : nlohmann::json()},
        {"shots", shot_stats},
        {"finished", utc_now()},
        {"resumes", resumes}}}};
  WTEX_TRY(assemble_session(folder, job, shots, exposure, record));
  folder.remove();
  return ok_status();
}

}  // namespace wtex::capture
