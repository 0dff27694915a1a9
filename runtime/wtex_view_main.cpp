// wtex-view: renders a .wtex container with Vulkan, headless to a file or in
// a window (runtime/window/):
//   wtex-view OBJECT.wtex --headless --out FRAME.png|FRAME.exr [options]
//   wtex-view OBJECT.wtex [--script FILE] [--no-vsync] [options]
#include <algorithm>
#include <cstdio>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/core/atomic_file.h"
#include "common/core/guarded_main.h"
#include "common/core/median.h"
#include "runtime/headless_presenter.h"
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

static int run_view(int argc, char** argv) {
  using namespace wtex::runtime;
  CLI::App app{"Render a .wtex container with Vulkan: in a window, or with --headless to a PNG or EXR file"};
  std::string input, out, mode_name = "full", timings, device, precision_name = "fp32", frame_format_name = "half";
  bool headless = false, validation = false, no_vsync = false, no_cull = false;
  std::string script;
  uint32_t width = 0, height = 0, frames = 1;
  std::optional<uint32_t> view_index;
  std::optional<double> azimuth, elevation, distance;
  double budget = 1.0;
  std::vector<uint32_t> lights;
  app.add_option("container", input, "the .wtex file")->required();
  app.add_flag("--headless", headless, "render to --out without a window");
  app.add_option("--out", out, "output image: .png (8-bit sRGB) or .exr (linear float); with --frames N, _0000 etc. is appended");
  // 0 would read as "unset": leaving the option out is how to get the camera's size.
  const CLI::Validator pixels(
      [](std::string& v) -> std::string {
        return v.find_first_not_of("0") == std::string::npos
                   ? "must be at least 1 pixel (leave it out for the captured camera's size)"
                   : "";
      },
      "PIXELS");
  app.add_option("--width", width, "image width (default: the captured camera's)")->check(pixels);
  app.add_option("--height", height, "image height (default: the captured camera's)")->check(pixels);
  app.add_option("--view-index", view_index, "render exactly the camera and lights of captured view N");
  app.add_option("--azimuth", azimuth, "orbit camera azimuth in degrees about object +y (default: view 0's)");
  app.add_option("--elevation", elevation, "orbit camera elevation in degrees (default: view 0's)");
  app.add_option("--distance", distance, "orbit camera distance from the mesh centre (default: view 0's)");
  app.add_option("--light", lights,
                 "rig light index (metadata extra.lights) to switch on instead of the captured ones; repeatable")
      ->delimiter(',');
  app.add_option("--mode", mode_name, "full | model | residual | diffuse | specular");
  app.add_option("--budget", budget, "share of each block's largest coefficients to decode, in (0, 1]");
  app.add_option("--precision", precision_name,
                 "GPU coefficient entries: fp32 (default) | fp16 (half the entry bytes; separable containers; "
                 "a coefficient beyond +-65504 is clamped there and counted as fp16_clamped)");
  app.add_option("--frame-format", frame_format_name,
                 "colour target: half (default; RGBA16F, 11 significant bits, faster) | float (RGBA32F: the "
                 "shader's float32 result, for EXR output that keeps it)");
  app.add_option("--frames", frames, "render an orbit of N frames (azimuth steps of 360/N from --azimuth, default 0)");
  app.add_option("--timings", timings, "write GPU timestamp medians as JSON");
  app.add_option("--device", device, "Vulkan device: index or name substring (default: discrete GPU, else any, else CPU)");
  app.add_flag("--validation", validation, "enable the Khronos validation layer (always on in debug builds)");
  app.add_flag("--no-cull", no_cull,
               "decode and draw back-facing patches too (by default faces whose outward side points away "
               "from the camera are skipped; exact for closed meshes)");
  app.add_flag("--no-vsync", no_vsync, "window: present without waiting for vertical sync");
  app.add_option("--script", script, "window: play timed actions from FILE (format below and in docs/runtime.md)");
  app.footer(std::string("Without --headless a window opens (mouse: left-drag orbits, right/shift-drag pans, "
                         "ctrl-drag moves the light, wheel dollies, double-click re-centres; keys: F frames, "
                         "0-9 captured views, arrows step the sampling axes, S screenshot, shift+S with overlay; "
                         "--mode also takes 'error'). --width/--height size the window.\n") +
             wtex::runtime::window::script_help());
  CLI11_PARSE(app, argc, argv);
  auto precision = parse_decode_precision(precision_name);
  if (!precision) return fail(precision.error().message());
  auto frame_format = parse_frame_format(frame_format_name);
  if (!frame_format) return fail(frame_format.error().message());

#ifndef NDEBUG
  validation = true;
#endif
  if (!headless) {
    if (!out.empty()) return fail("--out needs --headless");
    if (frames != 1) return fail("--frames needs --headless");
    if (azimuth || elevation || distance || !lights.empty())
      return fail("the window starts at a captured view (--view-index); --azimuth/--elevation/--distance/--light need --headless");
    auto wmode = wtex::runtime::window::parse_display_mode(mode_name);
    if (!wmode) return fail("--mode must be one of full|model|residual|diffuse|specular|error");
    if (!(budget > 0 && budget <= 1)) return fail("--budget must be in (0, 1]");
    wtex::runtime::window::WindowAppOptions w;
    w.container = input;
    w.context.validation = validation;
    w.context.device = device;
    w.mode = *wmode;
    w.budget = budget;
    w.width = width;
    w.height = height;
    w.view_index = view_index;
    w.vsync = !no_vsync;
    w.cull_back_faces = !no_cull;
    w.precision = precision.value();
    w.frame_format = frame_format.value();
    if (!script.empty()) w.script = script;
    w.timings = timings;
    return wtex::runtime::window::run_window_app(w);
  }
  if (!script.empty() || no_vsync) return fail("--script and --no-vsync are for the window (without --headless)");
  if (out.empty()) return fail("--out FRAME.png|FRAME.exr is required");
  auto mode = parse_render_mode(mode_name);
  if (!mode) return fail(mode.error().message());
  if (!(budget > 0 && budget <= 1)) return fail("--budget must be in (0, 1]");
  if (frames < 1) return fail("--frames must be at least 1");
  if (width > uint32_t(wtex::kMaxImageDimension) || height > uint32_t(wtex::kMaxImageDimension))
    return fail("--width/--height must be at most " + std::to_string(wtex::kMaxImageDimension));
  // The image writers' cap, checked before anything is rendered.
  if (uint64_t(width) * height > wtex::kMaxImagePixels)
    return fail("--width x --height must be at most " + std::to_string(wtex::kMaxImagePixels) + " pixels");
  if (view_index && frames > 1) return fail("--view-index renders one captured view; it cannot be combined with --frames");
  if (view_index && (azimuth || elevation || distance))
    return fail("--view-index cannot be combined with --azimuth/--elevation/--distance");
  auto presenter = HeadlessPresenter::make(out, frames);
  if (!presenter) return fail(presenter.error().message());

  ViewerOptions options;
  options.context.validation = validation;
  options.context.device = device;
  options.mode = mode.value();
  options.budget = budget;
  options.cull_back_faces = !no_cull;
  options.precision = precision.value();
  options.frame_format = frame_format.value();
  auto viewer = Viewer::open(input, options);
  if (!viewer) return fail(viewer.error().message());
  Viewer& v = *viewer.value();
  if (v.fp16_clamped() > 0)
    std::fprintf(stderr, "wtex-view: warning: %s: %llu coefficient(s) beyond the float16 range, clamped to +-65504\n",
                 input.c_str(), static_cast<unsigned long long>(v.fp16_clamped()));

  std::vector<double> decode_ms, draw_ms, frame_ms, table_ms;
  for (uint32_t i = 0; i < frames; ++i) {
    ViewRequest req;
    req.view_index = view_index;
    req.width = width;
    req.height = height;
    req.elevation_deg = elevation;
    req.distance = distance;
    req.azimuth_deg = azimuth;
    if (!lights.empty()) req.lights = lights;
    // Orbit: N azimuth steps of 360/N from --azimuth (default 0).
    if (frames > 1) req.azimuth_deg = azimuth.value_or(0.0) + 360.0 * i / frames;
    auto view = setup_view(v.container(), req);
    if (!view) return fail(input + ": " + view.error().message());
    // The frame number says how far the run got (a GPU fault names only its call).
    const std::string frame_name = "frame " + std::to_string(i + 1) + " of " + std::to_string(frames);
    auto t = v.render(view.value());
    if (!t) return fail(input + ": rendering " + frame_name + ": " + t.error().message());
    // A decode of a new sample or blend: frames that only topped up blocks
    // turning to face the camera count in frame_ms, not here.
    if (t->new_samples > 0) {
      decode_ms.push_back(t->decode_ms);
      table_ms.push_back(t->table_ms);
    }
    draw_ms.push_back(t->draw_ms);
    frame_ms.push_back(t->frame_ms);
    auto img = v.read_frame();
    if (!img) return fail(input + ": reading back " + frame_name + ": " + img.error().message());
    auto st = presenter->present(img.value(), i);
    if (!st) return fail(st.error().message());
  }
  const uint32_t faults = v.context().validation_faults();
  if (!timings.empty()) {
    nlohmann::json j = {{"device", v.context().device_name()},
                        {"decode_ms_median", median(decode_ms)},
                        {"draw_ms_median", median(draw_ms)},
                        {"frame_ms_median", median(frame_ms)},
                        {"table_ms_median", median(table_ms)},
                        {"frames", frames},
                        {"precision", precision_name},
                        {"frame_format", frame_format_name},
                        {"fp16_clamped", v.fp16_clamped()},
                        {"validation", v.context().validation_enabled()},
                        {"validation_messages", faults}};
    auto st = wtex::write_file_atomic(timings, j.dump(2) + "\n");
    if (!st) return fail(st.error().message());
  }
  // Only now do the frames reach their paths: a failure at any frame above
  // (a GPU fault, a full disk) returned with the staged ones still hidden,
  // and the presenter's destructor removed them.
  if (auto st = presenter->commit(); !st) return fail(st.error().message());
  if (faults > 0) return fail(std::to_string(faults) + " Vulkan validation warning(s)/error(s)");
  return 0;
}

int main(int argc, char** argv) {
  // A valid but large request can still exhaust host memory (the frame
  // read-back, its conversion): an error like any other, and the unwinding
  // removes the staged frames.
  return wtex::guarded_main("wtex-view", [&] { return run_view(argc, argv); },
                            "try a smaller --width/--height or object");
}
