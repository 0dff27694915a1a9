// wtex-view: renders a .wtex container with Vulkan, headless to a file or in
// a window (runtime/window/):
//   wtex-view OBJECT.wtex --headless --out FRAME.png|FRAME.exr [options]
//   wtex-view OBJECT.wtex [--script FILE] [--no-vsync] [options]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/cli/cli.h"
#include "common/cli/json_stamp.h"
#include "common/core/allocator_tuning.h"
#include "common/core/atomic_file.h"
#include "common/core/guarded_main.h"
#include "common/core/median.h"
#include "runtime/frame_loop.h"
#include "runtime/headless_frames.h"
#include "runtime/headless_presenter.h"
#include "runtime/texel_frames.h"
#include "runtime/viewer.h"
#include "runtime/window/viewer_script.h"
#include "runtime/window/window_app.h"

namespace {

using wtex::median;

int fail(const std::string& message) {
  std::fprintf(stderr, "wtex-view: %s\n", message.c_str());
  return 1;
}

}  // namespace

namespace {

// Everything the command line says.
struct ViewArgs {
  std::string input, out, mode_name = "full", timings, device, precision_name = "fp32", frame_format_name = "half";
  bool headless = false, validation = false, no_vsync = false, no_cull = false, force = false;
  wtex::cli::Verbosity verbosity;
  std::string script, at, sweep, session;
  std::optional<double> light_azimuth, light_zenith;
  uint32_t width = 0, height = 0, frames = 1, settle_frames = 0;
  std::optional<double> frame_budget_ms;  // headless default 0 (off), window 16
  std::optional<uint32_t> view_index;
  std::optional<double> azimuth, elevation, distance;
  double budget = 1.0;
  std::vector<uint32_t> lights;
  wtex::runtime::DecodePrecision precision = wtex::runtime::DecodePrecision::Fp32;
  wtex::runtime::FrameFormat frame_format = wtex::runtime::FrameFormat::Half;
};

void add_options(CLI::App& app, ViewArgs& a) {
  wtex::cli::add_version(app, "wtex-view");
  app.add_option("container", a.input, "the .wtex file")->required();
  app.add_flag("--headless", a.headless, "render to -o/--output without a window");
  wtex::cli::add_output(app, a.out,
                        "output image: .png (8-bit sRGB) or .exr (linear float); with --frames N, _0000 etc. is "
                        "appended (--out is the same option)",
                        "--out");
  wtex::cli::add_verbosity(app, a.verbosity, "no warnings on stderr",
                           "also print the version and, headless, the decode, draw and frame medians on stderr");
  // 0 would read as "unset": leaving the option out is how to get the camera's size.
  const CLI::Validator pixels(
      [](std::string& v) -> std::string {
        return v.find_first_not_of("0") == std::string::npos
                   ? "must be at least 1 pixel (leave it out for the captured camera's size)"
                   : "";
      },
      "PIXELS");
  app.add_option("--width", a.width, "image width (default: the captured camera's)")->check(pixels);
  app.add_option("--height", a.height, "image height (default: the captured camera's)")->check(pixels);
  app.add_option("--view-index", a.view_index, "render exactly the camera and lights of captured view N");
  app.add_option("--azimuth", a.azimuth, "orbit camera azimuth in degrees about object +y (default: view 0's)");
  app.add_option("--elevation", a.elevation, "orbit camera elevation in degrees (default: view 0's)");
  app.add_option("--distance", a.distance, "orbit camera distance from the mesh centre (default: view 0's)");
  app.add_option("--light", a.lights,
                 "rig light index (metadata extra.lights) to switch on instead of the captured ones; repeatable")
      ->delimiter(',');
  app.add_option("--at", a.at,
                 "NAME=VALUE[,NAME=VALUE...]: put the frame at this point of the sampling grid (each axis by value, "
                 "in its units: degrees for angles; on a grid point or between them); the lights follow the light axes");
  app.add_option("--light-azimuth", a.light_azimuth, "set the light axis whose name holds 'azimuth' (degrees)");
  app.add_option("--light-zenith", a.light_zenith, "set the light axis whose name holds 'zenith' (degrees)");
  app.add_option("--sweep", a.sweep,
                 "with --frames N: the camera stays and sampling axis NAME moves (a periodic axis over one period, "
                 "an open one from its first value to its last)");
  app.add_option("--mode", a.mode_name, "full | model | residual | diffuse | specular");
  app.add_option("--budget", a.budget, "share of each block's largest coefficients to decode, in (0, 1]");
  app.add_option("--precision", a.precision_name,
                 "GPU coefficient entries: fp32 (default) | fp16 (half the entry bytes; separable containers; "
                 "a coefficient beyond +-65504 is clamped there and counted as fp16_clamped)");
  app.add_option("--frame-format", a.frame_format_name,
                 "colour target: half (default; RGBA16F, 11 significant bits, faster) | float (RGBA32F: the "
                 "shader's float32 result, for EXR output that keeps it)");
  app.add_option("--frames", a.frames, "render an orbit of N frames (azimuth steps of 360/N from --azimuth, default 0)");
  app.add_option("--frame-budget-ms", a.frame_budget_ms,
                 "the frame-time governor's target: frames while the view moves render at the resolution scale "
                 "that keeps the GPU frame time within it, upscaled; 0 turns it off (default: 16 in the window, "
                 "0 headless, where it applies to the moving frames of --frames N)");
  app.add_option("--settle-frames", a.settle_frames,
                 "headless, with --frames: K more frames at the last view without movement (the governor returns "
                 "to full resolution)");
  app.add_option("--timings", a.timings, "write GPU timestamp medians as JSON");
  wtex::cli::add_force(app, a.force, "replace the output images and the --timings file if they exist");
  app.add_option("--device", a.device, "Vulkan device: index or name substring (default: discrete GPU, else any, else CPU)");
  app.add_flag("--validation", a.validation, "enable the Khronos validation layer (always on in debug builds)");
  app.add_flag("--no-cull", a.no_cull,
               "decode and draw back-facing patches too (by default faces whose outward side points away "
               "from the camera are skipped; exact for closed meshes)");
  app.add_flag("--no-vsync", a.no_vsync, "window: present without waiting for vertical sync");
  app.add_option("--script", a.script, "window: play timed actions from FILE (format below and in docs/runtime.md)");
  app.add_option("--session", a.session,
                 "window: the capture session the container was encoded from; the overlay then shows the ratio as "
                 "wtex-encode defines it (the session's valid samples x 3 / the file less its mesh) and the PSNR "
                 "against the captured photograph");
  app.footer(std::string("Without --headless a window opens (mouse: left-drag orbits, right/shift-drag pans, "
                         "ctrl-drag moves the light, wheel dollies, double-click re-centres; keys: F frames, "
                         "0-9 captured views, arrows step the sampling axes, S screenshot, shift+S with overlay, "
                         "H collapses the overlay; --mode also takes 'error'; a texel-session container shows its "
                         "patch, drag moving the view axes and ctrl-drag the light axes). --width/--height size "
                         "the window.\n") +
             wtex::runtime::window::script_help());
}

int run_window(const ViewArgs& a) {
  if (!a.out.empty()) return fail("-o/--output needs --headless");
  if (a.frames != 1) return fail("--frames needs --headless");
  if (a.settle_frames != 0) return fail("--settle-frames needs --headless");
  if (a.frame_budget_ms && !(*a.frame_budget_ms >= 0 && std::isfinite(*a.frame_budget_ms)))
    return fail("--frame-budget-ms must be 0 (off) or a positive number of milliseconds");
  if (a.azimuth || a.elevation || a.distance || !a.lights.empty() || !a.at.empty() || a.light_azimuth ||
      a.light_zenith || !a.sweep.empty())
    return fail("the window starts at a captured view (--view-index); --azimuth/--elevation/--distance/--light/--at/"
                "--light-azimuth/--light-zenith/--sweep need --headless");
  auto wmode = wtex::runtime::window::parse_display_mode(a.mode_name);
  if (!wmode) return fail("--mode must be one of full|model|residual|diffuse|specular|error");
  if (!(a.budget > 0 && a.budget <= 1)) return fail("--budget must be in (0, 1]");
  if (!a.timings.empty())
    if (auto problem = wtex::cli::output_problem(a.timings, false, a.force)) return fail(*problem);
  wtex::runtime::window::WindowAppOptions w;
  w.container = a.input;
  w.context.validation = a.validation;
  w.context.device = a.device;
  w.mode = *wmode;
  w.budget = a.budget;
  w.width = a.width;
  w.height = a.height;
  w.view_index = a.view_index;
  w.vsync = !a.no_vsync;
  w.cull_back_faces = !a.no_cull;
  w.precision = a.precision;
  w.frame_format = a.frame_format;
  if (!a.script.empty()) w.script = a.script;
  if (!a.session.empty()) w.session = a.session;
  w.timings = a.timings;
  w.frame_budget_ms = a.frame_budget_ms.value_or(16.0);
  return wtex::runtime::window::run_window_app(w);
}

// The headless options that must hold before anything is rendered.
std::optional<std::string> headless_option_error(const ViewArgs& a) {
  if (!a.script.empty() || a.no_vsync || !a.session.empty())
    return "--script, --session and --no-vsync are for the window (without --headless)";
  if (a.out.empty()) return "-o/--output FRAME.png|FRAME.exr is required";
  if (!(a.budget > 0 && a.budget <= 1)) return "--budget must be in (0, 1]";
  if (a.frames < 1) return "--frames must be at least 1";
  if (a.frame_budget_ms && !(*a.frame_budget_ms >= 0 && std::isfinite(*a.frame_budget_ms)))
    return "--frame-budget-ms must be 0 (off) or a positive number of milliseconds";
  if (a.width > uint32_t(wtex::kMaxImageDimension) || a.height > uint32_t(wtex::kMaxImageDimension))
    return "--width/--height must be at most " + std::to_string(wtex::kMaxImageDimension);
  // The image writers' cap, checked before anything is rendered.
  if (uint64_t(a.width) * a.height > wtex::kMaxImagePixels)
    return "--width x --height must be at most " + std::to_string(wtex::kMaxImagePixels) + " pixels";
  if (a.view_index && a.frames > 1 && a.sweep.empty())
    return "--view-index renders one captured view; it cannot be combined with --frames (unless with --sweep)";
  if (a.view_index && (a.azimuth || a.elevation || a.distance))
    return "--view-index cannot be combined with --azimuth/--elevation/--distance";
  return std::nullopt;
}

wtex::Status write_headless_timings(const ViewArgs& a, const wtex::runtime::Viewer& v,
                                    const wtex::runtime::HeadlessFigures& f) {
  nlohmann::json j = {{"device", v.context().device_name()},
                            {"decode_ms_median", median(f.decode_ms)},
                            {"draw_ms_median", median(f.draw_ms)},
                            {"frame_ms_median", median(f.frame_ms)},
                            {"table_ms_median", median(f.table_ms)},
                            {"frames", a.frames + a.settle_frames},
                            {"frame_budget_ms", a.frame_budget_ms.value_or(0.0)},
                            {"resolution_scale", f.resolution_scale},
                            {"frame_ms", f.frame_ms},
                            {"draw_ms", f.draw_ms},
                            {"precision", a.precision_name},
                            {"frame_format", a.frame_format_name},
                            {"decode_path", v.decode_path()},
                            {"fp16_clamped", v.fp16_clamped()},
                            {"validation", v.context().validation_enabled()},
                            {"validation_messages", v.context().validation_faults()}};
  wtex::cli::stamp_json(j, "wtex-view-timings", 2, "wtex-view");
  return wtex::write_file_atomic(a.timings, j.dump(2) + "\n");
}

// --verbose: the medians a --timings file would hold.
void print_figures(const wtex::runtime::HeadlessFigures& f) {
  std::fprintf(stderr, "decode %.3f ms, draw %.3f ms, frame %.3f ms (medians of %zu frame(s))\n", median(f.decode_ms),
               median(f.draw_ms), median(f.frame_ms), f.frame_ms.size());
}

// A texel-session container: the patch on a camera-facing quad at the
// point --at and the light shortcuts name (runtime/texel_patch_frame.h).
int run_texel_headless(const ViewArgs& a, wtex::runtime::Viewer& v, wtex::runtime::HeadlessPresenter& presenter) {
  using namespace wtex::runtime;
  if (a.view_index || a.azimuth || a.elevation || a.distance || !a.lights.empty() || a.frame_budget_ms.value_or(0) != 0 ||
      a.settle_frames != 0 || (a.frames > 1 && a.sweep.empty()))
    return fail(a.input + ": a texel-session container has no camera or rig: set the point with --at, "
                          "--light-azimuth/--light-zenith and --sweep NAME --frames N");
  wtex::decode::AxisPositions at;
  if (a.light_azimuth) at.emplace_back("light_azimuth", *a.light_azimuth);
  if (a.light_zenith) at.emplace_back("light_zenith", *a.light_zenith);
  if (!a.at.empty()) {
    auto parsed = wtex::decode::parse_axis_positions(a.at);
    if (!parsed) return fail(parsed.error().message());
    at.insert(at.end(), parsed->begin(), parsed->end());
  }
  TexelFrames frames(v, at, a.frames, a.sweep, a.width ? a.width : 256, a.height ? a.height : 256, a.input);
  if (auto st = run_frame_loop(frames, presenter); !st) return fail(st.error().message());
  if (!a.timings.empty())
    if (auto st = write_headless_timings(a, v, HeadlessFigures{}); !st) return fail(st.error().message());
  if (auto st = presenter.commit(); !st) return fail(st.error().message());
  const uint32_t faults = v.context().validation_faults();
  if (faults > 0) return fail(std::to_string(faults) + " Vulkan validation warning(s)/error(s)");
  return 0;
}

int run_headless(const ViewArgs& a) {
  using namespace wtex::runtime;
  if (auto e = headless_option_error(a)) return fail(*e);
  auto mode = parse_render_mode(a.mode_name);
  if (!mode) return fail(mode.error().message());
  auto presenter = HeadlessPresenter::make(a.out, a.frames + a.settle_frames);
  if (!presenter) return fail(presenter.error().message());
  // Every output path, before the device starts and anything is rendered.
  for (uint32_t i = 0; i < a.frames + a.settle_frames; ++i)
    if (auto problem = wtex::cli::output_problem(presenter->path_of(i).string(), false, a.force)) return fail(*problem);
  if (!a.timings.empty())
    if (auto problem = wtex::cli::output_problem(a.timings, false, a.force)) return fail(*problem);
  // The program owns the device; the viewer draws on it.
  ContextOptions co;
  co.validation = a.validation;
  co.device = a.device;
  auto ctx = Context::create(co);
  if (!ctx) return fail(ctx.error().message());
  ViewerOptions options;
  options.mode = mode.value();
  options.budget = a.budget;
  options.cull_back_faces = !a.no_cull;
  options.precision = a.precision;
  options.frame_format = a.frame_format;
  auto viewer = Viewer::open(*ctx.value(), a.input, options);
  if (!viewer) return fail(viewer.error().message());
  Viewer& v = *viewer.value();
  if (v.fp16_clamped() > 0 && !a.verbosity.quiet)
    std::fprintf(stderr, "wtex-view: warning: %s: %llu coefficient(s) beyond the float16 range, clamped to +-65504\n",
                 a.input.c_str(), static_cast<unsigned long long>(v.fp16_clamped()));
  if (wtex::runtime::is_texel_container(v.container())) return run_texel_headless(a, v, presenter.value());
  ViewRequest req;
  req.view_index = a.view_index;
  req.width = a.width;
  req.height = a.height;
  req.elevation_deg = a.elevation;
  req.distance = a.distance;
  req.azimuth_deg = a.azimuth;
  if (!a.lights.empty()) req.lights = a.lights;
  if (!a.at.empty()) {
    auto at = wtex::decode::parse_axis_positions(a.at);
    if (!at) return fail(at.error().message());
    req.at = std::move(at.value());
  }
  req.light_azimuth_deg = a.light_azimuth;
  req.light_zenith_deg = a.light_zenith;
  HeadlessFrames frames(v, req, a.frames, a.input, a.sweep, a.frame_budget_ms.value_or(0.0), a.settle_frames);
  if (auto st = run_frame_loop(frames, presenter.value()); !st) return fail(st.error().message());
  if (!a.timings.empty())
    if (auto st = write_headless_timings(a, v, frames.figures()); !st) return fail(st.error().message());
  if (a.verbosity.verbose) print_figures(frames.figures());
  // Only now do the frames reach their paths: a failure at any frame above
  // (a GPU fault, a full disk) returned with the staged ones still hidden,
  // and the presenter's destructor removed them.
  if (auto st = presenter->commit(); !st) return fail(st.error().message());
  const uint32_t faults = v.context().validation_faults();
  if (faults > 0) return fail(std::to_string(faults) + " Vulkan validation warning(s)/error(s)");
  return 0;
}

int run_view(int argc, char** argv) {
  CLI::App app{"Render a .wtex container with Vulkan: in a window, or with --headless to a PNG or EXR file"};
  ViewArgs a;
  add_options(app, a);
  if (auto rc = wtex::cli::parse(app, "wtex-view", argc, argv)) return *rc;
  wtex::cli::announce(a.verbosity, "wtex-view");
  auto precision = wtex::runtime::parse_decode_precision(a.precision_name);
  if (!precision) return fail(precision.error().message());
  a.precision = precision.value();
  auto frame_format = wtex::runtime::parse_frame_format(a.frame_format_name);
  if (!frame_format) return fail(frame_format.error().message());
  a.frame_format = frame_format.value();
#ifndef NDEBUG
  a.validation = true;
#endif
  return a.headless ? run_headless(a) : run_window(a);
}

}  // namespace

int main(int argc, char** argv) {
  // Before the first large allocation; a refusal only costs page faults.
  (void)wtex::keep_freed_memory_for_reuse();
  // A valid but large request can still exhaust host memory (the frame
  // read-back, its conversion): an error like any other, and the unwinding
  // removes the staged frames.
  return wtex::guarded_main("wtex-view", [&] { return run_view(argc, argv); },
                            "try a smaller --width/--height or object");
}
