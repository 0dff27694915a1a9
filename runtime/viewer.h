// One opened container on the program's Vulkan device: upload, per-view
// decode, draw, read-back, with GPU timestamps around the decode and the
// draw. The program creates the Context once (as Filament's Engine owns the
// device) and opens every container on it: opening another file creates
// no second device, and the presenter (surface, swapchain, overlay) that
// shows the frames stays as it is.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "common/container/container_reader.h"
#include "runtime/atlas_slots.h"
#include "runtime/cpu_reference_renderer.h"
#include "runtime/frame_renderer.h"
#include "runtime/patch_culling.h"
#include "runtime/residual_decoder.h"
#include "runtime/view_setup.h"
#include "runtime/viewer_bench_options.h"

namespace wtex::runtime {

// What a user of wtex-view chooses (the paths only benchmarks and tests
// switch are in ViewerBenchOptions).
struct ViewerOptions {
  RenderMode mode = RenderMode::Full;
  double budget = 1.0;
  // Skip faces whose outward side points away from the camera: the draw
  // culls them and (separable containers) the decode skips their patches,
  // which keep what they last held (runtime/patch_culling.h). Exact for
  // closed meshes; turn off to see inside open ones, or to read the whole
  // residual atlas of a view.
  bool cull_back_faces = true;
  // Separable containers: the GPU entries' coefficient precision
  // (--precision; docs/runtime.md, "Float16 entries").
  DecodePrecision precision = DecodePrecision::Fp32;
  // The colour target (--frame-format): RGBA16F by default, RGBA32F to keep
  // the shader's float32 result (runtime/frame_renderer.h).
  FrameFormat frame_format = FrameFormat::Half;
};

struct FrameTimings {
  double decode_ms = 0;  // GPU: the decode dispatches of this frame (0 when nothing had to be decoded)
  double draw_ms = 0;    // GPU: the render pass
  double frame_ms = 0;   // GPU: both
  double table_ms = 0;   // CPU: synthesis tables or rows of the decodes
  bool decoded = false;  // some residual was decoded for this frame
  uint32_t decodes = 0;         // atlas slots decoded into (0, 1 or 2)
  uint64_t decoded_blocks = 0;  // blocks those decodes wrote
  // Slots that started on a new grid sample or blend this frame; the other
  // decodes only added blocks that turned to face the camera.
  uint32_t new_samples = 0;
  double resolution_scale = 1.0;  // the share of the width and height rendered (runtime/frame_governor.h)
};

class Viewer {
 public:
  // `ctx` must outlive the viewer. Errors name the file: missing, corrupt,
  // not drawable on this device, ...
  static Result<std::unique_ptr<Viewer>> open(const Context& ctx, const std::filesystem::path& path,
                                              const ViewerOptions& options, const ViewerBenchOptions& bench = {});
  ~Viewer();

  const container::ContainerView& container() const { return container_.view(); }
  const Context& context() const { return ctx_; }
  Status set_budget(double fraction);
  // Which residual decode runs (ResidualDecoder::describe), or "none"
  // without a residual.
  std::string decode_path() const;
  // How the draw reads the albedo and residual patches: "sampler bilinear"
  // (one filtered fetch per image) or "shader bilinear" (four texelFetch).
  std::string draw_lookup() const;
  // The draw calls a frame makes: 1, or the chunks of a mesh whose arrays
  // exceed one storage binding (GpuContainer::mesh_chunks).
  size_t mesh_parts() const { return gpu_ && !gpu_->mesh_chunks.empty() ? gpu_->mesh_chunks.size() : 1; }
  // How the decode writes the residual atlas: "buffer stores (packed
  // linear atlas)" (CPU device, GpuContainer::residual_aliased),
  // "imageStore" (the tiled atlas), or "none" without a residual.
  std::string atlas_writes() const;
  // Whether the raw coefficient entries and block table are on the device:
  // only the Mallat and ungrouped decodes read them (UploadOptions).
  bool raw_coefficients_uploaded() const { return gpu_ && gpu_->raw_coefficients; }
  // --precision fp16: coefficients of the budget prefix beyond the half
  // range, clamped to ±65504 (0 for fp32 or without a residual).
  uint64_t fp16_clamped() const { return decoder_ ? decoder_->fp16_clamped() : 0; }
  // The window switches modes live; the next render() uses it (and decodes
  // the residual then if the new mode needs it and the view has none yet).
  void set_mode(RenderMode mode) { options_.mode = mode; }
  RenderMode mode() const { return options_.mode; }
  double budget() const { return options_.budget; }
  // The colour target of the last render() (GENERAL layout after the
  // frame), for a presenter that copies it on the GPU; null before the
  // first frame. Replaced when the frame size changes.
  const Image* frame_target() const { return renderer_ ? &renderer_->color_target() : nullptr; }
  // The rectangle the last frame cleared and rendered (ViewerBenchOptions::clear_object_rect).
  PixelRect last_render_area() const { return renderer_ ? renderer_->render_area() : PixelRect{}; }
  // Whether render(view) would decode a new grid sample or blend into an
  // atlas slot (not only top up blocks that turned to face the camera): a
  // dry run of the slot plan on a copy, for the frame-time governor.
  bool would_decode_new_sample(const ViewSetup& view) const;
  // Decodes what the view's residual needs and the atlas slots do not hold
  // yet (runtime/atlas_slots.h), then draws.
  // `resolution_scale` in (0, 1]: render round(scale × size) pixels and
  // upscale (the frame-time governor; read_frame returns the full size).
  Result<FrameTimings> render(const ViewSetup& view, double resolution_scale = 1.0);
  // The same frame recorded into the application's `cb` (begun, outside a
  // render pass) instead of submitted (runtime/viewer_record.cpp): the
  // decode the view needs, then the draw, leaving frame_target() in GENERAL
  // layout. The CPU side (synthesis row, uniforms) is written now, so `cb`
  // must be submitted and have completed before the next render() or
  // record() (one frame in flight). A blend that needs two new decodes
  // submits the first at once: a decoder holds one prepared decode. GPU
  // times are 0 but for such a first decode: the application times its
  // own command buffer.
  Result<FrameTimings> record(VkCommandBuffer cb, const ViewSetup& view);
  // The pixels the last frame rendered, the top-left corner of frame_target().
  uint32_t rendered_width() const { return renderer_ ? renderer_->rendered_width() : 0; }
  uint32_t rendered_height() const { return renderer_ ? renderer_->rendered_height() : 0; }
  // Linear RGB, or RGBA with alpha = coverage.
  Result<ImageF> read_frame(bool with_coverage = false) const;
  // The last frame's residual atlas (3 layers of atlas width*height floats,
  // channel-major): its atlas slots summed on the CPU with the weights the
  // draw used (zero before the first frame).
  Result<std::vector<float>> read_residual_atlas() const;
  // Forgets what the atlas slots hold, so the next render() decodes its view
  // afresh (the window times several decodes of one view so).
  void forget_decoded() { slots_.forget_all(); }
  // Reconstructs every grid sample in turn (validation / benchmark); returns
  // the summed GPU decode ms and the summed CPU table ms.
  Result<std::pair<double, double>> decode_all_samples();

 private:
  Viewer(const Context& ctx, const ViewerOptions& options, const ViewerBenchOptions& bench)
      : ctx_(ctx), options_(options), bench_(bench) {}
  Status upload(const std::filesystem::path& path);
  Status ensure_renderer(uint32_t width, uint32_t height);
  std::vector<uint32_t> visible_blocks(const ViewSetup& view) const;
  // Runs one decode of the slot plan; the slot forgets it on failure.
  Status run_decode(const SlotDecode& d, FrameTimings& t);
  // Submits `work` between two timestamps and waits; the GPU ms between
  // them (0 without timestamps).
  Result<double> submit_timed(const std::function<void(VkCommandBuffer)>& work);
  Result<double> submit_decode_timed();
  // Prepares `d` and records its dispatch into `cb` (record()).
  Status record_decode(VkCommandBuffer cb, const SlotDecode& d, FrameTimings& t);
  // The atlas slots' plan for `view` (which samples to decode, the draw
  // weights), counting its new samples in `t`; none when the frame draws no
  // residual (no coefficients, or a model-only mode).
  std::optional<SlotPlan> residual_plan(const ViewSetup& view, FrameTimings& t);
  // The frame's uniforms for `view` with the slots' draw weights.
  Status set_frame_uniforms(const ViewSetup& view, const std::array<float, kResidualSlots>& weights,
                            double resolution_scale);

  const Context& ctx_;
  ViewerOptions options_;
  ViewerBenchOptions bench_;
  container::Container container_;
  std::optional<GpuContainer> gpu_;
  std::unique_ptr<ResidualDecoder> decoder_;
  std::unique_ptr<FrameRenderer> renderer_;
  uint32_t width_ = 0, height_ = 0;
  std::optional<PatchCulling> culling_;  // a decode of block subsets with cull_back_faces
  AtlasSlots slots_{0, false};
  std::array<float, kResidualSlots> slot_weights_{};  // of the last frame's draw
  VkOwner<VkQueryPool> queries_;
};

// The uniforms of one frame (object→clip from the OpenCV intrinsics, lights, lobe).
gpu::FrameUniforms frame_uniforms(const ViewSetup& view, const container::ContainerView& c, const decode::Lobe& lobe,
                                  RenderMode mode);

}  // namespace wtex::runtime
