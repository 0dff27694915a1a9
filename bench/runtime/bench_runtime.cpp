// Runtime benchmark on the selected Vulkan device (lavapipe in CI): prints
// decode ms for new views, frame ms at the requested size, and the GPU full
// decode (every grid sample) against the CPU full decode (BlockDecoder over
// every block) of the same container in the same run. A program that prints
// figures, not a timed test.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/core/allocator_tuning.h"
#include "common/core/median.h"
#include "common/core/parallel.h"
#include "common/decode/block_decoder.h"
#include "runtime/cpu_reference_renderer.h"
#include "runtime/viewer.h"

namespace {
using wtex::median;
}  // namespace

int main(int argc, char** argv) {
  using namespace wtex::runtime;
  // As wtex-view does: the open's figures are the viewer's.
  (void)wtex::keep_freed_memory_for_reuse();
  CLI::App app{"wtex-view runtime benchmark"};
  std::string input, device, precision = "fp32";
  uint32_t width = 1280, height = 720, views = 12;
  double budget = 1.0;
  bool validation = false, no_cull = false, no_variants = false, no_full_decode = false;
  int check_view = -1;
  uint64_t coefficient_binding_bytes = 0;
  double orbit_step = 2.5;
  uint32_t orbit_frames = 48;
  app.add_option("container", input, "the .wtex file")->required();
  app.add_option("--width", width, "frame width");
  app.add_option("--height", height, "frame height");
  app.add_option("--views", views, "new (interpolated) views to decode and draw");
  app.add_option("--budget", budget, "coefficient budget fraction");
  app.add_option("--device", device, "Vulkan device index or name");
  app.add_flag("--validation", validation, "enable validation (slower; off for timing)");
  app.add_flag("--no-cull", no_cull, "decode and draw back-facing patches too");
  app.add_option("--precision", precision, "GPU coefficient entries: fp32 | fp16 (as wtex-view --precision)");
  app.add_option("--check-view", check_view,
                 "also render captured view N on the GPU and with the CPU reference and print the PSNR over covered pixels");
  app.add_option("--coefficient-binding-bytes", coefficient_binding_bytes,
                 "split the grouped entries across storage bindings of at most this many bytes (0: the device's "
                 "maxStorageBufferRange), to time the split decode");
  app.add_option("--orbit-step", orbit_step, "degrees of azimuth between the frames of the smooth orbit");
  app.add_option("--orbit-frames", orbit_frames, "frames of the smooth orbit (0: none)");
  // A 1M-face container holds GBs per viewer on lavapipe, and its full
  // decodes take minutes: these keep a run to the one viewer's figures.
  app.add_flag("--no-variants", no_variants, "skip the float-target and whole-clear viewers (one viewer in memory)");
  app.add_flag("--no-full-decode", no_full_decode, "skip the GPU and CPU full decodes of every grid sample");
  CLI11_PARSE(app, argc, argv);

  ViewerOptions o;
  o.budget = budget;
  o.cull_back_faces = !no_cull;
  ViewerBenchOptions bench;
  bench.coefficient_binding_bytes = coefficient_binding_bytes;
  auto pr = parse_decode_precision(precision);
  if (!pr) {
    std::fprintf(stderr, "bench_runtime: %s\n", pr.error().message().c_str());
    return 1;
  }
  o.precision = pr.value();
  // One device for every viewer below, as in wtex-view.
  ContextOptions co;
  co.validation = validation;
  co.device = device;
  auto ctx = Context::create(co);
  if (!ctx) {
    std::fprintf(stderr, "bench_runtime: %s\n", ctx.error().message().c_str());
    return 1;
  }
  const auto open0 = std::chrono::steady_clock::now();
  auto vr = Viewer::open(*ctx.value(), input, o, bench);
  const double open_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - open0).count();
  if (!vr) {
    std::fprintf(stderr, "bench_runtime: %s\n", vr.error().message().c_str());
    return 1;
  }
  Viewer& v = *vr.value();
  const auto& c = v.container();
  std::printf("device            %s\n", v.context().device_name().c_str());
  std::printf("container         %s: %u faces, patch %u, %zu blocks, %llu entries, %s decomposition\n",
              input.c_str(), c.mesh.face_count(), c.atlas.patch_size,
              c.coefficients ? c.coefficients->block_count() : size_t(0),
              static_cast<unsigned long long>(c.coefficients ? c.coefficients->entry_count() : 0),
              c.coefficients ? wtex::container::block_decomposition_name(c.coefficients->decomposition()) : "no");
  std::printf("open              %.2f s wall (read, upload, entries grouped by sample, pipelines)\n", open_s);
  std::printf("decode path       %s\n", v.decode_path().c_str());
  std::printf("draw lookup       %s\n", v.draw_lookup().c_str());
  std::printf("atlas writes      %s\n", v.atlas_writes().c_str());
  if (v.fp16_clamped() > 0)
    std::printf("fp16 clamped      %llu coefficients beyond the half range, clamped to +-65504\n",
                static_cast<unsigned long long>(v.fp16_clamped()));
  std::printf("culling           %s\n", no_cull ? "off" : "back-facing patches skipped (decode) and culled (draw)");
  // The viewer's device memory once it has drawn a view (its decode lists
  // and staging grown), before the other viewers below add theirs.
  {
    ViewRequest first;
    first.width = width;
    first.height = height;
    auto view = setup_view(c, first);
    if (!view || !v.render(view.value())) {
      std::fprintf(stderr, "bench_runtime: %s: the first view failed\n", input.c_str());
      return 1;
    }
    const double mib = 1024.0 * 1024.0;
    std::printf("device memory     %.1f MiB held by the viewer after its first frame (peak %.1f MiB, staging "
                "included)\n",
                double(ctx.value()->device_memory_bytes()) / mib, double(ctx.value()->peak_device_memory_bytes()) / mib);
  }

  // What two draw choices cost: a viewer per variant draws every view right
  // after the main one, so the draws of a view are seconds apart at most.
  struct DrawVariant {
    const char* label;
    std::unique_ptr<Viewer> viewer;
    std::vector<double> draw_ms, ratio;
  };
  DrawVariant variants[2] = {{"float target    ", nullptr, {}, {}}, {"whole clear     ", nullptr, {}, {}}};
  const char* variant_notes[2] = {"--frame-format float (RGBA32F target)",
                                  "the whole target cleared and rendered every frame (clear_object_rect off)"};
  for (int k = 0; k < 2 && !no_variants; ++k) {
    ViewerOptions vo = o;
    ViewerBenchOptions vb = bench;
    if (k == 0) vo.frame_format = FrameFormat::Float;
    if (k == 1) vb.clear_object_rect = false;
    auto r = Viewer::open(*ctx.value(), input, vo, vb);
    if (!r) {
      std::fprintf(stderr, "bench_runtime: %s\n", r.error().message().c_str());
      return 1;
    }
    variants[k].viewer = std::move(r.value());
  }
  std::vector<double> area_share;
  std::vector<double> decode_ms, table_ms, draw_ms, frame_ms, wall_ms, redraw_wall_ms, redraw_ms;
  for (uint32_t i = 0; i < views; ++i) {
    // Azimuths between the captured samples: each one is a new blend.
    ViewRequest req;
    req.azimuth_deg = 360.0 * (i + 0.37) / views;
    req.width = width;
    req.height = height;
    auto view = setup_view(c, req);
    if (!view) {
      std::fprintf(stderr, "bench_runtime: %s\n", view.error().message().c_str());
      return 1;
    }
    const auto w0 = std::chrono::steady_clock::now();
    auto t = v.render(view.value());
    const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count();
    if (!t) {
      std::fprintf(stderr, "bench_runtime: %s\n", t.error().message().c_str());
      return 1;
    }
    // What the new view's draw cleared and rendered: its mesh rectangle with the last view's.
    const double area = double(v.last_render_area().area()) / (double(width) * height);  // sizes >= 1
    // The same view again: no decode, the draw alone (what a window redraw costs).
    const auto r0 = std::chrono::steady_clock::now();
    auto redrawn = v.render(view.value());
    if (!redrawn) return 1;
    const double redraw = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - r0).count();
    // Each variant: its own decode, then a redraw timed against ours.
    for (DrawVariant& dv : variants) {
      if (!dv.viewer) continue;  // --no-variants
      if (!dv.viewer->render(view.value()).ok()) return 1;
      auto vr = dv.viewer->render(view.value());
      if (!vr) return 1;
      if (i == 0) continue;
      dv.draw_ms.push_back(vr->draw_ms);
      // Both redraws > 0: timestamps of a render pass that drew the mesh.
      if (redrawn->draw_ms > 0) dv.ratio.push_back(vr->draw_ms / redrawn->draw_ms);
    }
    if (i == 0) continue;  // first frame: pipeline warm-up
    area_share.push_back(area);
    redraw_ms.push_back(redrawn->draw_ms);
    wall_ms.push_back(wall);
    redraw_wall_ms.push_back(redraw);
    decode_ms.push_back(t->decode_ms);
    table_ms.push_back(t->table_ms);
    draw_ms.push_back(t->draw_ms);
    frame_ms.push_back(t->frame_ms);
  }
  std::printf("new-view decode   %.2f ms GPU median (+ %.2f ms CPU synthesis table); views %.1f deg apart: each "
              "lands where no atlas slot holds its samples and decodes its blend once\n",
              median(decode_ms), median(table_ms), 360.0 / views);
  std::printf("draw %ux%u     %.2f ms GPU median (RGBA16F target, the default)\n", width, height, median(draw_ms));
  std::printf("  redraw          %.2f ms GPU median: the same view drawn again (no decode; what the variants below "
              "are compared with)\n",
              median(redraw_ms));
  std::printf("  render area     %.0f %% of the frame (median) for a new view: its mesh's screen rectangle with the "
              "last view's\n",
              100.0 * median(area_share));
  for (int k = 0; k < 2 && !no_variants; ++k)
    std::printf("  %s%.2f ms GPU median redraw with %s; median ratio to the default's redraw of the same view %.3f\n",
                variants[k].label, median(variants[k].draw_ms), variant_notes[k], median(variants[k].ratio));
  std::printf("frame (decode+draw) %.2f ms GPU median\n", median(frame_ms));
  std::printf("frame wall clock  %.2f ms median for a new view (CPU setup + uploads + submit + GPU + wait); "
              "%.2f ms to redraw an unchanged view\n",
              median(wall_ms), median(redraw_wall_ms));

  // A smooth orbit, as a window drag makes it: most frames stay between the
  // same two captured views and reuse both decoded samples (Viewer::render,
  // atlas slots); a frame that crosses to the next pair decodes one sample.
  // The same orbit with a second viewer that decodes every view's blend
  // (ViewerBenchOptions::sample_slots off), alternating frame by frame.
  if (orbit_frames > 0) {
    ViewerBenchOptions blend_options = bench;
    blend_options.sample_slots = false;
    auto br = Viewer::open(*ctx.value(), input, o, blend_options);
    if (!br) {
      std::fprintf(stderr, "bench_runtime: %s\n", br.error().message().c_str());
      return 1;
    }
    Viewer& blend_viewer = *br.value();
    std::vector<double> all, blend_all, blend_decode, by_new[3], decode_one;
    for (uint32_t i = 0; i <= orbit_frames; ++i) {
      ViewRequest req;
      req.azimuth_deg = 3.7 + orbit_step * i;
      req.width = width;
      req.height = height;
      auto view = setup_view(c, req);
      if (!view) return 1;
      auto t = v.render(view.value());
      auto tb = blend_viewer.render(view.value());
      if (!t || !tb) {
        std::fprintf(stderr, "bench_runtime: %s\n", (!t ? t.error() : tb.error()).message().c_str());
        return 1;
      }
      if (i == 0) continue;  // the first frame decodes from scratch
      all.push_back(t->frame_ms);
      by_new[std::min<uint32_t>(t->new_samples, 2)].push_back(t->frame_ms);
      if (t->new_samples == 1) decode_one.push_back(t->decode_ms);
      blend_all.push_back(tb->frame_ms);
      blend_decode.push_back(tb->decode_ms);
    }
    std::printf("smooth orbit      %u frames %.1f deg apart at %ux%u, frame (decode+draw) GPU medians:\n", orbit_frames,
                orbit_step, width, height);
    std::printf("  sample slots    %.2f ms; %zu frames kept both samples (decoding at most newly visible blocks): "
                "%.2f ms; %zu decoded one new grid sample: %.2f ms (its decode %.2f ms); %zu decoded two: %.2f ms\n",
                median(all), by_new[0].size(), median(by_new[0]), by_new[1].size(), median(by_new[1]),
                median(decode_one), by_new[2].size(), median(by_new[2]));
    std::printf("  blend per view  %.2f ms (decode %.2f ms): every frame decodes its blend (sample_slots off)\n",
                median(blend_all), median(blend_decode));
  }

  if (c.coefficients && !no_full_decode) {
    auto full = v.decode_all_samples();
    if (!full) {
      std::fprintf(stderr, "bench_runtime: %s\n", full.error().message().c_str());
      return 1;
    }
    std::printf("GPU full decode   %.1f ms GPU (+ %.1f ms CPU tables), all grid samples\n", full->first, full->second);
    auto dec = wtex::decode::BlockDecoder::make(*c.coefficients);
    if (!dec) return 1;
    // wtex-eval's full decode: BlockDecoder::decode of every block, blocks
    // spread over the cores (encoder/core/evaluation.cpp); also on one thread.
    for (int threads : {1, 0}) {
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<double> sinks(c.coefficients->block_count(), 0.0);
      bool failed = false;
      wtex::parallel_for(
          c.coefficients->block_count(),
          [&](size_t b0, size_t b1) {
            for (size_t b = b0; b < b1; ++b) {
              auto t = dec->decode(*c.coefficients, b, budget);
              if (!t) failed = true;
              else sinks[b] = t.value()[0];
            }
          },
          threads);
      if (failed) return 1;
      const double cpu = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      double sink = 0;
      for (double x : sinks) sink += x;
      std::printf("CPU full decode   %.1f ms (BlockDecoder over every block, %s, checksum %.3g)\n", cpu,
                  threads == 1 ? "1 thread" : "all cores, as wtex-eval", sink);
    }
  }
  if (check_view >= 0) {
    auto view = setup_view(c, ViewRequest{uint32_t(check_view), {}, {}, {}, 0, 0});
    if (!view) {
      std::fprintf(stderr, "bench_runtime: %s\n", view.error().message().c_str());
      return 1;
    }
    if (!v.render(view.value()).ok()) return 1;
    auto gpu = v.read_frame(true);
    const auto t0 = std::chrono::steady_clock::now();
    auto cpu = render_cpu_reference(c, view.value(), RenderMode::Full, budget);
    const double cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!gpu || !cpu) {
      std::fprintf(stderr, "bench_runtime: render check failed\n");
      return 1;
    }
    double se = 0;
    size_t both = 0, either = 0;
    for (int y = 0; y < gpu->height; ++y)
      for (int x = 0; x < gpu->width; ++x) {
        const bool a = gpu->at(x, y, 3) > 0.5f, b = cpu->coverage.at(x, y, 0) > 0;
        either += a || b;
        if (!(a && b)) continue;
        ++both;
        for (int k = 0; k < 3; ++k) se += std::pow(double(gpu->at(x, y, k)) - cpu->color.at(x, y, k), 2);
      }
    const double mse = both ? se / (3.0 * both) : 0;  // no covered pixel: reported as 0 pixels below
    std::printf("render check      view %d %ux%u: %.1f dB PSNR over %zu pixels covered by both (%zu by either); "
                "CPU reference %.0f ms\n",
                check_view, view->width, view->height, mse > 0 ? 10 * std::log10(1 / mse) : 999.0, both, either, cpu_ms);
  }
  std::printf("validation msgs   %u\n", v.context().validation_faults());
  return 0;
}
