// wtex-capture: V4L2 acquisition of a capture session (docs/capture.md).
#include <linux/videodev2.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "capture/capture_folder.h"
#include "capture/capture_run.h"
#include "capture/interrupt.h"
#include "capture/operator_prompt.h"
#include "capture/recording_source.h"
#include "capture/replay_source.h"
#include "capture/v4l2_list.h"
#include "capture/v4l2_source.h"
#include "common/cli/cli.h"
#include "common/core/guarded_main.h"
#include "common/mesh/gltf_io.h"

namespace fs = std::filesystem;
using namespace wtex;
using namespace wtex::capture;

namespace {

int fail(const std::string& msg, int code = 1) {
  std::fprintf(stderr, "wtex-capture: %s\n", msg.c_str());
  return code;
}

}  // namespace

static int run_tool(int argc, char** argv) {
  CLI::App app{"wtex-capture: record a capture session (linear EXR images + session.json) from a V4L2 camera "
               "looking through a linear polarizer at an object on a turntable."};
  std::string output, calibration_file, mesh_file, device = "/dev/video0", replay, format = "yuyv", response_file,
                                                   record_raw;
  int width = 0, height = 0;
  double fps = 0, auto_advance = -1;
  int64_t exposure_us = 0, gain = 0;
  CaptureJob job;
  std::vector<double> polarizers = {0, 90};
  bool list = false, resume = false, restart = false, no_dark = false, auto_exposure = false;
  wtex::cli::Verbosity verbosity;
  wtex::cli::add_version(app, "wtex-capture");
  app.add_flag("--list", list, "list the V4L2 devices with their formats, sizes and frame rates, then exit");
  wtex::cli::add_output(app, output, "session folder to create (written only when every shot is done)");
  app.add_option("--calibration", calibration_file, "camera intrinsics, turntable pose and lights (docs/session.md)");
  app.add_option("--mesh", mesh_file, "the object's glTF mesh, in the calibration's object coordinates");
  auto* dev = app.add_option("--device", device, "V4L2 capture node")->capture_default_str();
  auto* rep = app.add_option("--replay", replay, "play a raw-frame recording folder instead of a camera");
  rep->excludes(dev);
  app.add_option("--record-raw", record_raw, "also save every raw frame into this folder (replayable with --replay)");
  app.add_option("--format", format, "pixel format: yuyv | mjpeg")->capture_default_str();
  app.add_option("--width", width, "frame width (default: the calibration's)");
  app.add_option("--height", height, "frame height (default: the calibration's)");
  app.add_option("--fps", fps, "frame rate to request (default: the driver's)");
  auto* exp = app.add_option("--exposure-us", exposure_us, "fixed exposure time in microseconds (auto exposure is off)");
  auto* gn = app.add_option("--gain", gain, "fixed sensor gain, driver units");
  app.add_flag("--keep-auto-exposure", auto_exposure,
               "leave auto exposure, auto gain and auto white balance as they are (not radiometric; for tests of a "
               "camera only)");
  app.add_option("--average", job.average, "frames averaged per shot")->capture_default_str()->check(CLI::Range(1, 1024));
  app.add_option("--discard", job.discard, "frames dropped after every control change and operator step")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  app.add_option("--dark-frames", job.dark_frames, "frames averaged into the dark frame")
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  app.add_flag("--no-dark", no_dark, "do not capture or subtract a dark frame");
  app.add_option("--response", response_file, "measured camera response curve (default: the sRGB transfer function)");
  app.add_option("--views", job.protocol.views, "turntable steps (>= 2: one view is not a sampling axis)")
      ->capture_default_str()
      ->check(CLI::Range(2, 100000));
  app.add_option("--step-deg", job.protocol.step_deg, "turntable step in degrees")->capture_default_str();
  app.add_option("--start-deg", job.protocol.start_deg, "turntable angle of the first view")->capture_default_str();
  app.add_option("--polarizer", polarizers, "polarizer angles in degrees, comma-separated (>= 2 distinct)")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--auto-advance", auto_advance,
                 "do not prompt: wait this many seconds at every step (motorized turntable and polarizer)");
  app.add_flag("--resume", resume, "continue the interrupted capture of --output");
  app.add_flag("--restart", restart, "discard the interrupted capture of --output and start again");
  wtex::cli::add_force(app, job.overwrite,
                       "replace an existing session at --output and write into an existing --record-raw "
                       "folder (--overwrite is the same flag)",
                       "--overwrite");
  wtex::cli::add_verbosity(app, verbosity, "no progress lines", "also print the version on stderr");
  if (auto rc = wtex::cli::parse(app, "wtex-capture", argc, argv)) return *rc;
  job.quiet = verbosity.quiet;
  wtex::cli::announce(verbosity, "wtex-capture");

  if (list) {
    auto s = list_devices(stdout, *dev ? device : std::string());
    return s.ok() ? 0 : fail(s.error().message());
  }
  if (output.empty()) return fail("-o/--output is required (or --list)");
  // The session folder, before the calibration, the mesh and the camera.
  // --resume and --restart continue or replace an interrupted capture there.
  if (!resume && !restart) {
    if (auto problem = wtex::cli::output_problem(output, true, job.overwrite)) return fail(*problem);
    if (!record_raw.empty())
      if (auto problem = wtex::cli::output_problem(record_raw, true, job.overwrite)) return fail(*problem);
  }
  if (calibration_file.empty()) return fail("--calibration FILE.json is required (docs/session.md, calibration files)");
  if (mesh_file.empty()) return fail("--mesh FILE.gltf is required (the object's mesh in calibration coordinates)");
  if (resume && restart) return fail("--resume and --restart exclude each other");
  if (!(job.protocol.step_deg > 0 && job.protocol.step_deg <= 360)) return fail("--step-deg must be in (0, 360]");
  if (polarizers.size() < 2) return fail("--polarizer needs at least two angles (e.g. 0,90)");
  for (size_t i = 0; i < polarizers.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (polarizers[i] == polarizers[j]) return fail("--polarizer angles must be distinct");
  if (*exp && exposure_us <= 0) return fail("--exposure-us must be > 0");
  job.protocol.polarizer_deg = polarizers;
  job.dark = !no_dark;
  job.target = output;
  if (*exp) job.controls.exposure_us = exposure_us;
  if (*gn) job.controls.gain = gain;
  job.controls.manual_exposure = !auto_exposure;

  // Every input is checked before the camera is touched.
  auto fourcc = parse_capture_fourcc(format);
  if (!fourcc) return fail(fourcc.error().message());
  auto calibration = load_calibration(calibration_file);
  if (!calibration) return fail(calibration.error().message());
  job.calibration = *calibration;
  auto mesh = load_gltf(mesh_file);
  if (!mesh) return fail(mesh.error().message());
  job.mesh = std::move(*mesh);
  ResponseCurve response = ResponseCurve::srgb();
  if (!response_file.empty()) {
    auto r = ResponseCurve::load(response_file);
    if (!r) return fail(r.error().message());
    response = *r;
  }
  std::error_code ec;
  if (fs::exists(output, ec) && !job.overwrite)
    return fail(output + ": already exists (pass --force to replace a finished session)");
  FrameFormat requested;
  requested.fourcc = *fourcc;
  requested.width = width ? width : job.calibration.intrinsics.width;
  requested.height = height ? height : job.calibration.intrinsics.height;
  job.source_id = replay.empty() ? "v4l2:" + device : "replay:" + fs::absolute(replay).lexically_normal().string();
  auto folder = CaptureFolder::open(output, capture_settings_json(job, requested),
                                    resume ? FolderMode::Resume : restart ? FolderMode::Restart : FolderMode::Fresh);
  if (!folder) return fail(folder.error().message());
  // A fresh capture that fails before its first image leaves nothing behind
  // (a later run must not be told to --resume an empty capture).
  auto fail_early = [&](const std::string& msg) {
    if (!folder->resumed() && folder->shots_done() == 0 && !folder->progress().contains("dark")) folder->remove();
    return fail(msg);
  };

  std::unique_ptr<FrameSource> source;
  if (!replay.empty()) {
    auto r = ReplaySource::open(replay);
    if (!r) return fail_early(r.error().message());
    if (r.value()->format().fourcc != *fourcc)
      return fail_early(replay + ": the recording holds '" + fourcc_string(r.value()->format().fourcc) + "' frames, not '" +
                  fourcc_string(*fourcc) + "' (--format)");
    source = std::move(*r);
  } else {
    V4l2Options o;
    o.device = device;
    o.fourcc = *fourcc;
    o.width = requested.width;
    o.height = requested.height;
    o.fps = fps;
    auto v = V4l2Source::open(o);
    if (!v) return fail_early(v.error().message());
    // Every queued buffer may hold a frame from before the last step.
    if (job.discard < static_cast<int>(v.value()->buffer_count())) {
      std::fprintf(stderr, "note: --discard raised to %zu, the number of driver buffers\n", v.value()->buffer_count());
      job.discard = static_cast<int>(v.value()->buffer_count());
    }
    source = std::move(*v);
  }
  std::unique_ptr<RecordingSource> recorder;
  FrameSource* frames = source.get();
  if (!record_raw.empty()) {
    recorder = std::make_unique<RecordingSource>(*source, record_raw);
    frames = recorder.get();
  }

  install_interrupt_handler();
  auto op = auto_advance >= 0 ? make_auto_advance(stderr, auto_advance) : make_interactive_prompt(stderr, 0);
  if (folder->resumed() && !job.quiet)
    std::fprintf(stderr, "resuming: %zu shots already captured in %s\n", folder->shots_done(),
                 folder->dir().string().c_str());
  const Status s = run_capture(*frames, *folder, job, response, *op, stderr);
  if (recorder) {
    const Status r = recorder->finish();
    if (!r.ok()) std::fprintf(stderr, "wtex-capture: %s\n", r.error().message().c_str());
  }
  if (!s.ok()) {
    if (!folder->resumed() && folder->shots_done() == 0 && !folder->progress().contains("dark")) {
      folder->remove();  // nothing worth resuming
      return fail(s.error().message(), interrupted() ? 130 : 1);
    }
    const std::string keep = " (the finished shots are kept in " + folder->dir().string() +
                             "; run the same command with --resume to continue)";
    if (interrupted()) return fail(s.error().message() + keep, 130);
    return fail(s.error().message() + keep);
  }
  if (!job.quiet) std::fprintf(stderr, "session written: %s\n", output.c_str());
  return 0;
}

// An escaped exception (out of host memory) is an error line, not an abort.
int main(int argc, char** argv) { return wtex::guarded_main("wtex-capture", [&] { return run_tool(argc, argv); }); }
