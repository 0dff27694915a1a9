// One opened container on one Vulkan device: upload, per-view decode, draw,
// readback, with GPU timestamps around the decode and the draw.
#pragma once

#include <filesystem>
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
  // Separable containers, grouped entries: the most bytes one storage
  // binding of them may hold before they are split into chunks, one
  // dispatch each (0: the device's maxStorageBufferRange). Tests set it low
  // to split a small container.
  uint64_t entry_binding_bytes = 0;
  // Compute the draw's bilinear patch lookup in the shader (four texelFetch
  // per image) even where the sampler could filter: what a device without
  // linear float filtering runs; the tests compare the two lookups.
  bool shader_bilinear = false;
};

struct FrameTimings {
  double decode_ms = 0;  // GPU: residual clear + decode dispatch (0 when the view did not change)
  double draw_ms = 0;    // GPU: the render pass
  double frame_ms = 0;   // GPU: both
  double table_ms = 0;   // CPU: synthesis table of a new view
  bool decoded = false;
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
  // Decodes the residual when the view's weights changed, then draws.
  Result<FrameTimings> render(const ViewSetup& view);
  // Linear RGB, or RGBA with alpha = coverage.
  Result<ImageF> read_frame(bool with_coverage = false) const;
  // Residual atlas (3 layers of atlas width*height floats, channel-major).
  Result<std::vector<float>> read_residual_atlas() const;
  // Reconstructs every grid sample in turn (validation / benchmark); returns
  // the summed GPU decode ms and the summed CPU table ms.
  Result<std::pair<double, double>> decode_all_samples();

 private:
  Viewer() = default;
  Result<std::array<double, 2>> submit_timed(bool decode);
  container::Container container_;
  std::unique_ptr<Context> ctx_;
  std::optional<GpuContainer> gpu_;
  std::unique_ptr<ResidualDecoder> decoder_;
  std::unique_ptr<FrameRenderer> renderer_;
  uint32_t width_ = 0, height_ = 0;
  std::vector<decode::GridWeight> decoded_for_;
  std::optional<PatchCulling> culling_;      // separable decode with cull_back_faces
  std::vector<uint32_t> decoded_blocks_;     // the decode list of the last decode (culling only)
  bool have_decoded_ = false;
  VkQueryPool queries_ = VK_NULL_HANDLE;
  ViewerOptions options_;
};

// The uniforms of one frame (object→clip from the OpenCV intrinsics, lights, lobe).
gpu::FrameUniforms frame_uniforms(const ViewSetup& view, const container::ContainerView& c, const decode::Lobe& lobe,
                                  RenderMode mode);

}  // namespace wtex::runtime
