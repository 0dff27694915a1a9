// wtex-view's window end to end: under Xvfb (xvfb-run, lavapipe through the
// X11 surface, validation on) a script orbits, changes budget and mode,
// opens a bad file, saves screenshots and quits. The screenshots are taken
// without the overlay (the script's default), so they compare whole.
#include <cmath>
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../headless/runtime_test_util.h"
#include "xvfb_run.h"
#include "common/image/png_io.h"

namespace {
using runtime_test::bin;
using runtime_test::run;
using runtime_test::scratch;
using window_test::run_xvfb;
namespace fs = std::filesystem;

constexpr int kSize = 200;
constexpr int kCaptureSize = 160;  // the sphere session's camera

// Pixels of the overlay's red error text (linear 0.9, 0.05, 0.03 as sRGB codes).
size_t red_pixels(const wtex::ImageF& a) {
  size_t n = 0;
  for (size_t i = 0; i < a.pixel_count(); ++i)
    n += a.data[i * a.channels] > 0.7f && a.data[i * a.channels + 1] < 0.4f && a.data[i * a.channels + 2] < 0.4f;
  return n;
}

wtex::ImageF png(const fs::path& p) {
  auto r = wtex::read_png(p, wtex::TransferFunction::Linear);  // codes / 255, compared as they are
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
  return r.ok() ? r.value() : wtex::ImageF();
}

// PSNR in 8-bit codes (peak 1 = code 255) over all pixels.
double psnr(const wtex::ImageF& a, const wtex::ImageF& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  if (a.width != b.width || a.height != b.height || a.data.empty()) return 0;
  double se = 0;
  size_t n = 0;
  for (size_t i = 0; i < a.pixel_count(); ++i)
    for (int c = 0; c < 3; ++c, ++n) {
      const double d = a.data[i * a.channels + c] - b.data[i * b.channels + c];
      se += d * d;
    }
  return se > 0 ? -10 * std::log10(se / double(n)) : 99.0;  // n > 0: images are not empty
}

// Pixels where any channel differs by at least 2 codes.
size_t changed_pixels(const wtex::ImageF& a, const wtex::ImageF& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.pixel_count() && a.data.size() == b.data.size(); ++i) {
    bool diff = false;
    for (int c = 0; c < 3; ++c) diff |= std::abs(a.data[i * a.channels + c] - b.data[i * b.channels + c]) * 255 > 1.5;
    n += diff;
  }
  return n;
}

struct ViewerRun {
  int rc = 0;
  std::string log;
  nlohmann::json timings;
};

ViewerRun run_script(const std::string& script_text, const std::string& tag, const std::string& extra_args = "",
                     const fs::path& container = runtime_test::sphere_container(), int size = kSize) {
  runtime_test::select_lavapipe();
  const fs::path script = scratch() / (tag + "_script.txt"), timings = scratch() / (tag + "_timings.json");
  std::ofstream(script) << script_text;
  ViewerRun r;
  r.rc = run_xvfb(bin("wtex-view").string() + " " + container.string() + " --validation --width " + std::to_string(size) + " --height " + std::to_string(size) +
                 " --script " + script.string() + " --timings " + timings.string() + extra_args,
             &r.log);
  if (fs::exists(timings)) r.timings = nlohmann::json::parse(std::ifstream(timings));
  return r;
}

TEST(WindowXvfb, ScriptedSessionMatchesHeadlessWithoutValidationMessages) {
  const fs::path d = scratch();
  const fs::path bad = d / "bad.wtex";
  std::ofstream(bad) << "this is not a container";
  const std::string script =
      "0 view 3\n"
      "0.1 screenshot " + (d / "view3.png").string() + "\n"
      "0.1 screenshot " + (d / "view3_overlay.png").string() + " overlay\n"
      "0.2 budget 0.1\n"
      "0.2 screenshot " + (d / "budget10.png").string() + "\n"
      "0.3 budget 1\n"
      "0.3 orbit 25 10\n"
      "0.4 mode residual\n"
      "0.4 screenshot " + (d / "residual.png").string() + "\n"
      "0.5 mode error\n"
      "0.5 screenshot " + (d / "error.png").string() + "\n"
      "0.6 mode full\n"
      "0.6 open " + bad.string() + "\n"
      "0.7 view 3\n"
      "0.7 screenshot " + (d / "after_bad.png").string() + " overlay\n"
      "0.8 screenshot " + (d / "after_bad_plain.png").string() + "\n"
      "0.9 quit\n";
  const ViewerRun r = run_script(script, "main");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(r.log.find("vulkan validation"), std::string::npos) << r.log;
  ASSERT_TRUE(r.timings.is_object()) << r.log;
  EXPECT_TRUE(r.timings["validation"].get<bool>());
  EXPECT_EQ(r.timings["validation_messages"].get<int>(), 0);
  EXPECT_GT(r.timings["frames"].get<int>(), 5);
  // The bad file was reported and the window went on with the sphere.
  EXPECT_NE(r.log.find("cannot open " + bad.string()), std::string::npos) << r.log;

  // The screenshot at captured view 3 against --headless of the same view and size.
  const fs::path headless = d / "headless3.png";
  std::string log;
  ASSERT_EQ(run(bin("wtex-view").string() + " " + runtime_test::sphere_container().string() +
                    " --validation --headless --view-index 3 --width " + std::to_string(kSize) + " --height " +
                    std::to_string(kSize) + " --out " + headless.string(),
                &log),
            0)
      << log;
  const wtex::ImageF win = png(d / "view3.png"), ref = png(headless);
  ASSERT_EQ(win.width, kSize);
  ASSERT_EQ(win.height, kSize);
  EXPECT_GE(psnr(win, ref), 45.0);
  // Both say they hold sRGB codes: an sRGB chunk and no linear gAMA, which
  // made viewers show the window's screenshots washed out.
  for (const fs::path& shot : {d / "view3.png", headless}) {
    std::ifstream in(shot, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(bytes.find("sRGB"), std::string::npos) << shot;
    EXPECT_EQ(bytes.find("gAMA"), std::string::npos) << shot;
  }
  EXPECT_EQ(r.timings["schema"]["name"], "wtex-view-timings");
  EXPECT_TRUE(r.timings.contains("frame_ms_median") && r.timings.contains("decode_ms_median"));
  // The same view after the bad file: the old container is still shown.
  EXPECT_GE(psnr(png(d / "after_bad_plain.png"), ref), 45.0);
  // The overlay screenshot has the panel on it, and after the bad file its
  // red error message (absent from the same view's overlay before).
  const wtex::ImageF with_message = png(d / "after_bad.png"), before = png(d / "view3_overlay.png");
  EXPECT_GT(changed_pixels(with_message, ref), size_t(kSize * kSize / 20));
  EXPECT_GT(red_pixels(with_message), red_pixels(before) + 30) << red_pixels(before);

  // 10 % of the coefficients differs measurably from all of them: it
  // matches --headless --budget 0.1, and where the window and --headless
  // differ by sRGB rounding only (at most one code), 10 % moves many pixels
  // by two codes or more. (The sphere's residual is small, so PSNR alone
  // separates them by only a few dB.)
  const fs::path headless10 = d / "headless3_b10.png";
  ASSERT_EQ(run(bin("wtex-view").string() + " " + runtime_test::sphere_container().string() +
                    " --validation --headless --view-index 3 --budget 0.1 --width " + std::to_string(kSize) +
                    " --height " + std::to_string(kSize) + " --out " + headless10.string(),
                &log),
            0)
      << log;
  const wtex::ImageF tenth = png(d / "budget10.png"), ref10 = png(headless10);
  const double same_budget = psnr(win, ref), tenth_vs_full = psnr(tenth, win);
  std::printf("PSNR window/headless at view 3: %.2f dB (100 %%), %.2f dB (10 %%); window 10 %% vs 100 %%: %.2f dB, "
              "%zu pixels differ by 2+ codes\n",
              same_budget, psnr(tenth, ref10), tenth_vs_full, changed_pixels(tenth, win));
  EXPECT_GE(psnr(tenth, ref10), 45.0);
  EXPECT_LE(changed_pixels(win, ref), size_t(5));
  EXPECT_LE(changed_pixels(tenth, ref10), size_t(5));
  EXPECT_GT(changed_pixels(tenth, win), size_t(100));
  EXPECT_LT(tenth_vs_full, same_budget);
  // Residual mode and the heat map are other pictures again.
  EXPECT_LT(psnr(png(d / "residual.png"), win), 25.0);
  EXPECT_LT(psnr(png(d / "error.png"), win), 25.0);
}

// --precision fp16 reaches the window's decoder: the window says it decoded
// fp16 entries, and its frame matches --headless --precision fp16 of the
// same view as closely as the fp32 window matches fp32 headless. With
// --session the window's ratio is wtex-eval's (raw valid samples × 3 over
// the file less its mesh), its PSNR against the photograph is wtex-eval's
// image-space PSNR of the view, and its plot points are keyed by the view.
TEST(WindowXvfb, Fp16DecodeMatchesHeadlessFp16) {
  const fs::path d = scratch();
  const fs::path shot = d / "fp16_view3.png", headless = d / "fp16_headless3.png";
  const fs::path session = runtime_test::sphere_container().parent_path() / "session";
  const ViewerRun r = run_script("0 view 3\n0.1 screenshot " + shot.string() + "\n0.2 quit\n", "fp16",
                                 " --precision fp16 --session " + session.string(), runtime_test::sphere_container(),
                                 kCaptureSize);
  ASSERT_EQ(r.rc, 0) << r.log;
  ASSERT_TRUE(r.timings.is_object()) << r.log;
  const fs::path eval_json = d / "fp16_eval.json";
  std::string eval_log;
  ASSERT_EQ(run(bin("wtex-eval").string() + " " + runtime_test::sphere_container().string() + " " + session.string() +
                    " --json " + eval_json.string(),
                &eval_log),
            0)
      << eval_log;
  const nlohmann::json ev = nlohmann::json::parse(std::ifstream(eval_json));
  ASSERT_TRUE(r.timings["ratio"].is_number()) << r.timings.dump();
  EXPECT_NEAR(r.timings["ratio"].get<double>(), ev["ratio"].get<double>(), 1e-9 * ev["ratio"].get<double>());
  // The first frame (view 0) and view 3 at the same budget: two points, one per view.
  std::vector<int> views;
  for (const auto& p : r.timings["budget_points"]) {
    views.push_back(p["view"].get<int>());
    EXPECT_EQ(p["decodes"].get<int>(), 5);
  }
  EXPECT_EQ(views, (std::vector<int>{0, 3}));
  // Against the captured photograph of view 3 (I_d + I_s; the window at
  // the capture size) the window scores what wtex-eval's image-space score
  // gives that view, within 1 dB (wtex-eval ray casts through its depth
  // maps and leaves saturated pixels out).
  const nlohmann::json& p3 = r.timings["budget_points"][1];
  ASSERT_TRUE(p3["psnr_photo_db"].is_number()) << p3.dump();
  const double eval3 = ev["views"][3]["psnr_image_db"].get<double>();
  std::printf("view 3: window vs photograph %.2f dB, wtex-eval image-space %.2f dB\n",
              p3["psnr_photo_db"].get<double>(), eval3);
  EXPECT_NEAR(p3["psnr_photo_db"].get<double>(), eval3, 1.0);
  EXPECT_LT(p3["psnr_photo_db"].get<double>(), p3["psnr_db"].get<double>()) << "the photograph adds the fit's error";
  EXPECT_EQ(r.timings["decode_path"].get<std::string>(), "separable (unrolled, grouped, fp16)");
  EXPECT_EQ(r.timings["fp16_clamped"].get<int>(), 0);
  EXPECT_EQ(r.timings["validation_messages"].get<int>(), 0);
  std::string log;
  ASSERT_EQ(run(bin("wtex-view").string() + " " + runtime_test::sphere_container().string() +
                    " --validation --headless --precision fp16 --view-index 3 --width " + std::to_string(kCaptureSize) +
                    " --height " + std::to_string(kCaptureSize) + " --out " + headless.string(),
                &log),
            0)
      << log;
  const wtex::ImageF win = png(shot), ref = png(headless);
  ASSERT_EQ(win.width, kCaptureSize);
  EXPECT_GE(psnr(win, ref), 45.0);
  EXPECT_LE(changed_pixels(win, ref), size_t(5));
}

// On a turntable × lamp container the script moves the light along the
// light axis (`at light_index 2`, then a light drag of -30°: one lamp step
// back): each screenshot matches --headless --at at the same point, and
// the relit frames differ from the first lamp's.
TEST(WindowXvfb, ScriptMovesTheLightAlongTheLightAxis) {
  const fs::path d = scratch();
  const fs::path lamp = runtime_test::turntable_lights_container().container;
  const fs::path s0 = d / "lamp_0.png", s2 = d / "lamp_2.png", s1 = d / "lamp_1.png";
  const ViewerRun r = run_script("0 view 3\n0.1 screenshot " + s0.string() + "\n0.2 at light_index 2\n0.3 screenshot " +
                                     s2.string() + "\n0.4 light -30 0\n0.5 screenshot " + s1.string() + "\n0.6 quit\n",
                                 "lamp", "", lamp);
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(r.timings["validation_messages"].get<int>(), 0);
  const wtex::ImageF w0 = png(s0), w2 = png(s2), w1 = png(s1);
  EXPECT_LT(psnr(w0, w2), 30.0) << "lamp 2 lights the sphere from elsewhere";
  EXPECT_LT(psnr(w2, w1), 30.0);
  for (const auto& [value, shot] : {std::pair<int, const wtex::ImageF*>{2, &w2}, {1, &w1}}) {
    const fs::path ref = d / ("lamp_headless_" + std::to_string(value) + ".png");
    std::string log;
    ASSERT_EQ(run(bin("wtex-view").string() + " " + lamp.string() + " --validation --headless --view-index 3 --at "
                      "light_index=" + std::to_string(value) + " --width " + std::to_string(kSize) + " --height " +
                      std::to_string(kSize) + " --out " + ref.string(),
                  &log),
              0)
        << log;
    EXPECT_GE(psnr(*shot, png(ref)), 45.0) << "light_index " << value;
  }
}

// A texel-session container in the window: the script sets an axis, drags
// the light (the light axes) and orbits (the view axes) to a point between
// grid points; the screenshot matches --headless --at at that point, and
// differs from the first frame (every axis at its first value).
TEST(WindowXvfb, TexelContainerMatchesHeadlessAtThePoint) {
  const fs::path d = scratch();
  const fs::path texel = runtime_test::texel_container();
  const fs::path first = d / "texel_first.png", moved = d / "texel_moved.png", ref = d / "texel_headless.png";
  const ViewerRun r = run_script("0 screenshot " + first.string() +
                                     "\n0.1 at light_azimuth 180\n0.2 light 20 15\n0.3 orbit 30 20\n0.4 screenshot " +
                                     moved.string() + "\n0.5 quit\n",
                                 "texel", "", texel);
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(r.timings["validation_messages"].get<int>(), 0);
  std::string log;
  ASSERT_EQ(run(bin("wtex-view").string() + " " + texel.string() +
                    " --validation --headless --at light_azimuth=200,light_zenith=25,view_azimuth=30,view_zenith=30"
                    " --width " + std::to_string(kSize) + " --height " + std::to_string(kSize) + " --out " + ref.string(),
                &log),
            0)
      << log;
  const wtex::ImageF win = png(moved), head = png(ref);
  ASSERT_EQ(win.width, kSize);
  EXPECT_GE(psnr(win, head), 45.0);
  EXPECT_LE(changed_pixels(win, head), size_t(5));
  EXPECT_GT(changed_pixels(png(first), win), size_t(kSize * kSize / 4)) << "the light and view moved";
}

// The governor in the window: with a 1 ms budget, frames while the script
// orbits render below full resolution, and once input stops the next frame
// is at full resolution without any further action.
TEST(WindowXvfb, GovernorScalesWhileOrbitingAndRefinesWhenStill) {
  std::string script = "0 view 3\n";
  for (int i = 1; i <= 5; ++i) script += "0." + std::to_string(i) + " orbit 8 0\n";
  script += "1.2 quit\n";
  const ViewerRun r = run_script(script, "governor", " --frame-budget-ms 1");
  ASSERT_EQ(r.rc, 0) << r.log;
  const auto scales = r.timings["resolution_scale"].get<std::vector<double>>();
  ASSERT_GE(scales.size(), 6u);
  size_t below = 0;
  for (double v : scales) below += v < 1.0;
  EXPECT_GE(below, 3u) << "orbit frames at reduced resolution";
  EXPECT_EQ(scales.back(), 1.0) << "the last frame, after the orbit, is refined";
  EXPECT_EQ(r.timings["frame_budget_ms"].get<double>(), 1.0);
  const ViewerRun off = run_script(script, "governor_off", " --frame-budget-ms 0");
  ASSERT_EQ(off.rc, 0) << off.log;
  for (double v : off.timings["resolution_scale"].get<std::vector<double>>()) EXPECT_EQ(v, 1.0);
}

TEST(WindowXvfb, ResizeRecreatesTheSwapchainWithoutVsync) {
  const fs::path before = scratch() / "small.png", after = scratch() / "resized.png";
  runtime_test::select_lavapipe();
  const fs::path script = scratch() / "resize_script.txt", timings = scratch() / "resize_timings.json";
  std::ofstream(script) << "0 orbit 10 0\n0.1 dolly 0.7\n0.1 screenshot " << before.string()
                        << "\n0.2 resize 150 100\n0.3 pan 5 5\n0.4 screenshot " << after.string() << "\n0.5 quit\n";
  std::string log;
  ASSERT_EQ(run_xvfb(bin("wtex-view").string() + " " + runtime_test::sphere_container().string() +
                    " --validation --no-vsync --width 120 --height 90 --script " + script.string() + " --timings " +
                    timings.string(),
                &log),
            0)
      << log;
  EXPECT_EQ(png(before).width, 120);
  const wtex::ImageF img = png(after);
  EXPECT_EQ(img.width, 150);
  EXPECT_EQ(img.height, 100);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(timings));
  EXPECT_GE(j["swapchain_recreations"].get<int>(), 2);
  EXPECT_EQ(j["validation_messages"].get<int>(), 0);
  EXPECT_NE(j["present_mode"].get<std::string>().find("no vsync"), std::string::npos);
}

TEST(WindowXvfb, NoDisplaySaysSoAndSuggestsHeadless) {
  std::string log;
  const int rc = run("env -u DISPLAY -u WAYLAND_DISPLAY " + bin("wtex-view").string() + " " +
                         runtime_test::sphere_container().string(),
                     &log);
  EXPECT_NE(rc, 0);
  EXPECT_LT(rc, 128) << log;
  EXPECT_NE(log.find("no display"), std::string::npos) << log;
  EXPECT_NE(log.find("--headless"), std::string::npos) << log;
}

TEST(WindowXvfb, BadScriptAndBadContainerFailBeforeAWindow) {
  const fs::path script = scratch() / "bad_script.txt";
  std::ofstream(script) << "0 jump 3\n";
  std::string log;
  EXPECT_EQ(run_xvfb(bin("wtex-view").string() + " " + runtime_test::sphere_container().string() + " --script " +
                    script.string(),
                &log),
            1);
  EXPECT_NE(log.find("bad_script.txt:1"), std::string::npos) << log;
  const fs::path bad = scratch() / "bad2.wtex";
  std::ofstream(bad) << "nope";
  EXPECT_EQ(run_xvfb(bin("wtex-view").string() + " " + bad.string(), &log), 1);
  EXPECT_NE(log.find("bad2.wtex"), std::string::npos) << log;
}

}  // namespace
