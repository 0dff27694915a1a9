// wtex-view: renders a .wtex container with Vulkan. This build has the
// headless path only (the window presenter is a later issue):
//   wtex-view OBJECT.wtex --headless --out FRAME.png|FRAME.exr [options]
#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/core/atomic_file.h"
#include "runtime/headless_presenter.h"
#include "runtime/viewer.h"

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);  // n >= 2 in the even case
}

int fail(const std::string& message) {
  std::fprintf(stderr, "wtex-view: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wtex::runtime;
  CLI::App app{"Render a .wtex container with Vulkan (headless: to a PNG or EXR file)"};
  std::string input, out, mode_name = "full", timings, device;
  bool headless = false, validation = false;
  uint32_t width = 0, height = 0, frames = 1;
  std::optional<uint32_t> view_index;
  std::optional<double> azimuth, elevation, distance;
  double budget = 1.0;
  std::vector<uint32_t> lights;
  app.add_option("container", input, "the .wtex file")->required();
  app.add_flag("--headless", headless, "render to --out without a window (the only mode of this build)");
  app.add_option("--out", out, "output image: .png (8-bit sRGB) or .exr (linear float); with --frames N, _0000 etc. is appended");
  app.add_option("--width", width, "image width (default: the captured camera's)");
  app.add_option("--height", height, "image height (default: the captured camera's)");
  app.add_option("--view-index", view_index, "render exactly the camera and lights of captured view N");
  app.add_option("--azimuth", azimuth, "orbit camera azimuth in degrees about object +y (default: view 0's)");
  app.add_option("--elevation", elevation, "orbit camera elevation in degrees (default: view 0's)");
  app.add_option("--distance", distance, "orbit camera distance from the mesh centre (default: view 0's)");
  app.add_option("--light", lights,
                 "rig light index (metadata extra.lights) to switch on instead of the captured ones; repeatable")
      ->delimiter(',');
  app.add_option("--mode", mode_name, "full | model | residual | diffuse | specular");
  app.add_option("--budget", budget, "share of each block's largest coefficients to decode, in (0, 1]");
  app.add_option("--frames", frames, "render an orbit of N frames (azimuth steps of 360/N from --azimuth, default 0)");
  app.add_option("--timings", timings, "write GPU timestamp medians as JSON");
  app.add_option("--device", device, "Vulkan device: index or name substring (default: discrete GPU, else any, else CPU)");
  app.add_flag("--validation", validation, "enable the Khronos validation layer (always on in debug builds)");
  CLI11_PARSE(app, argc, argv);

#ifndef NDEBUG
  validation = true;
#endif
  if (!headless) return fail("only --headless rendering is available in this build");
  if (out.empty()) return fail("--out FRAME.png|FRAME.exr is required");
  auto mode = parse_render_mode(mode_name);
  if (!mode) return fail(mode.error().message());
  if (!(budget > 0 && budget <= 1)) return fail("--budget must be in (0, 1]");
  if (frames < 1) return fail("--frames must be at least 1");
  if (width > uint32_t(wtex::kMaxImageDimension) || height > uint32_t(wtex::kMaxImageDimension))
    return fail("--width/--height must be at most " + std::to_string(wtex::kMaxImageDimension));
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
  auto viewer = Viewer::open(input, options);
  if (!viewer) return fail(viewer.error().message());
  Viewer& v = *viewer.value();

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
    auto t = v.render(view.value());
    if (!t) return fail(input + ": " + t.error().message());
    if (t->decoded) {
      decode_ms.push_back(t->decode_ms);
      table_ms.push_back(t->table_ms);
    }
    draw_ms.push_back(t->draw_ms);
    frame_ms.push_back(t->frame_ms);
    auto img = v.read_frame();
    if (!img) return fail(img.error().message());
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
                        {"validation", v.context().validation_enabled()},
                        {"validation_messages", faults}};
    auto st = wtex::write_file_atomic(timings, j.dump(2) + "\n");
    if (!st) return fail(st.error().message());
  }
  if (faults > 0) return fail(std::to_string(faults) + " Vulkan validation warning(s)/error(s)");
  return 0;
}
