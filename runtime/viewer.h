// One opened container on one Vulkan device: upload, per-view decode, draw,
// readback, with GPU timestamps around the decode and the draw.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "common/container/container_reader.h"
#include "runtime/cpu_reference_renderer.h"
#include "runtime/frame_renderer.h"
#include "runtime/patch_culling.h"
#include "runtime/residual_decoder.h"
#include "runtime/view_setup.h"

namespace wtex::runtime {

struct ViewerOptions {
  ContextOptions context;
  RenderMode mode = RenderMode::Full;
  double budget = 1.0;
  // Skip faces whose outward side points away from the camera: the draw
  // culls them and (separable containers) the decode skips their patches,
  // which keep what they last held (runtime/patch_culling.h). Exact for
  // closed meshes; turn off to see inside open ones, or to read the whole
  // residual atlas of a view.
  bool cull_back_faces = true;
  // Separable containers: regroup entries by sample once per budget so a
  // view visits only the samples it uses (docs/runtime.md). Off: the
  // fallback that walks every entry (used when the offsets exceed a binding).
  bool group_entries_by_sample = true;
  // Separable containers: the GPU entries' coefficient precision
  // (--precision; docs/runtime.md, "Float16 entries").
  DecodePrecision precision = DecodePrecision::Fp32;
  // The most bytes of coefficient entries, or of the block table, one
  // storage binding may hold (0: the device's maxStorageBufferRange).
  // Grouped separable entries above it are split into chunks, one dispatch
  // each, with each chunk's block records bound on their own; raw entries
  // or a block table above it are not uploaded, and the paths that read
  // them (Mallat, ungrouped) refuse the container. Tests set it low to
  // split or refuse a small one.
  uint64_t coefficient_binding_bytes = 0;
  // The most bytes of one packed residual atlas slot one storage binding
  // may hold (0: maxStorageBufferRange): the decode binds one slot's
  // window at a time, so the atlas may exceed it; a slot above it gets the
  // tiled atlas (GpuContainer::residual). Tests set it low.
  uint64_t atlas_binding_bytes = 0;
  // Separable containers: decode each grid sample a view blends into its
  // own atlas slot and blend them in the draw, so views between the same
  // two samples decode nothing (render()). Off: every view's blend is
  // decoded into slot 0 whenever the weights change (what the Mallat path
  // always does); bench_runtime compares the two.
  bool sample_slots = true;
  // CPU devices: a LINEAR residual atlas written through an aliasing buffer
  // (GpuContainer::residual_aliased). Off: a tiled atlas and imageStore, the
  // path a GPU takes; the tests run both on lavapipe.
  bool alias_residual_atlas = true;
  // Compute the draw's bilinear patch lookup in the shader (four texelFetch
  // per image) even where the sampler could filter: what a device without
  // linear float filtering runs; the tests compare the two lookups.
  bool shader_bilinear = false;
  // The colour target (--frame-format): RGBA16F by default, RGBA32F to keep
  // the shader's float32 result (runtime/frame_renderer.h).
  FrameFormat frame_format = FrameFormat::Half;
  // Clear and render only the mesh's screen rectangle (with the previous
  // frame's): the rest of the target keeps its background. Off: the whole
  // target every frame; bench_runtime and the tests compare the two.
  bool clear_object_rect = true;
  // A variant of shaders/shade.frag as SPIR-V (FrameRendererOptions); empty:
  // the built-in shader. Only bench_draw_variants sets it.
  std::vector<uint32_t> fragment_spirv;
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
};

class Viewer {
 public:
  // Errors name the file: missing, corrupt, no Vulkan device, ...
  static Result<std::unique_ptr<Viewer>> open(const std::filesystem::path& path, const ViewerOptions& options);
  ~Viewer();

  const container::ContainerView& container() const { return container_.view(); }
  const Context& context() const { return *ctx_; }
  Status set_budget(double fraction);
  // Which residual decode runs: "separable (unrolled, grouped)",
  // "separable (loop, raw entries)" and the other two combinations (with
  // ", fp16" appended under --precision fp16, and ", N bindings" when the
  // grouped entries are split across N storage bindings),
  // "mallat (n-D table)", or "none" without a residual.
  std::string decode_path() const;
  // How the draw reads the albedo and residual patches: "sampler bilinear"
  // (one filtered fetch per image) or "shader bilinear" (four texelFetch).
  std::string draw_lookup() const;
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
  // The colour target of the last render() (RGBA32F, GENERAL layout after
  // the frame), for a presenter that copies it on the GPU; null before the
  // first frame. Replaced when the frame size changes.
  const Image* frame_target() const { return renderer_ ? &renderer_->color_target() : nullptr; }
  // The rectangle the last frame cleared and rendered (ViewerOptions::clear_object_rect).
  PixelRect last_render_area() const { return renderer_ ? renderer_->render_area() : PixelRect{}; }
  // Decodes what the view's residual needs and the atlas slots do not
  // hold yet, then draws. Atlas slots: on the separable path a view
  // blending at most two grid samples has each sample decoded on its own
  // (weight 1) into a slot of the residual atlas, and the fragment shader
  // sums the slots with the view's weights; a slot keeps its sample and
  // the blocks decoded for it, so a view moving between the same two
  // samples decodes nothing (or only blocks that turned to face the
  // camera), and crossing to the next pair decodes one sample. A view
  // where no slot holds either of its samples (a jump) gets its blend in
  // one decode; moving on between the same samples then decodes the two
  // apart. The Mallat path and views blending more than two samples always
  // decode the view's blend into slot 0, again when the weights change.
  Result<FrameTimings> render(const ViewSetup& view);
  // Linear RGB, or RGBA with alpha = coverage.
  Result<ImageF> read_frame(bool with_coverage = false) const;
  // The last frame's residual atlas (3 layers of atlas width*height floats,
  // channel-major): its atlas slots summed on the CPU with the weights the
  // draw used (zero before the first frame).
  Result<std::vector<float>> read_residual_atlas() const;
  // Reconstructs every grid sample in turn (validation / benchmark); returns
  // the summed GPU decode ms and the summed CPU table ms.
  Result<std::pair<double, double>> decode_all_samples();

 private:
  Viewer() = default;
  // What one atlas slot holds: nothing, one grid sample at weight 1, or a
  // view's blend; and, per block, whether it was decoded for that content.
  struct AtlasSlot {
    enum class Holds { Nothing, Sample, Blend } holds = Holds::Nothing;
    uint32_t sample = 0;                    // Holds::Sample
    std::vector<decode::GridWeight> blend;  // Holds::Blend
    std::vector<uint8_t> decoded;           // per block
  };
  // Decodes `weights` into `slot` for the blocks of `visible` it lacks.
  Status decode_into(AtlasSlot& slot, uint32_t index, const std::vector<decode::GridWeight>& weights,
                     const std::vector<uint32_t>& visible, FrameTimings& t);
  void forget_slots();
  // Submits `work` between two timestamps and waits; the GPU ms between
  // them (0 without timestamps).
  Result<double> submit_timed(const std::function<void(VkCommandBuffer)>& work);
  Result<double> submit_decode_timed();
  container::Container container_;
  std::unique_ptr<Context> ctx_;
  std::optional<GpuContainer> gpu_;
  std::unique_ptr<ResidualDecoder> decoder_;
  std::unique_ptr<FrameRenderer> renderer_;
  uint32_t width_ = 0, height_ = 0;
  std::optional<PatchCulling> culling_;      // separable decode with cull_back_faces
  AtlasSlot slots_[kResidualSlots];
  float slot_weights_[kResidualSlots] = {};  // of the last frame's draw
  VkQueryPool queries_ = VK_NULL_HANDLE;
  ViewerOptions options_;
};

// The uniforms of one frame (object→clip from the OpenCV intrinsics, lights, lobe).
gpu::FrameUniforms frame_uniforms(const ViewSetup& view, const container::ContainerView& c, const decode::Lobe& lobe,
                                  RenderMode mode);

}  // namespace wtex::runtime
