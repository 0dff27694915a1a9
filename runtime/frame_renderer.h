// The draw: one render pass into an RGBA16F or RGBA32F colour target (+ D32
// depth), per-face vertex pulling and the reflection-model fragment shader,
// specialized for the container's lobe, residual, slots and lights.
#pragma once

#include <memory>
#include <vector>

#include "common/image/image.h"
#include "runtime/gpu_container.h"
#include "runtime/screen_rect.h"
#include "shaders/runtime_layout.h"

namespace wtex::runtime {

// The colour target's format (--frame-format). Half keeps 11 significant
// bits (within 2^-10 relative: Vulkan lets the write round toward zero;
// far below an 8-bit PNG step) and halves the bytes every pixel writes;
// Float keeps the shader's float32 result for EXR output (bench_runtime
// times the two; docs/performance.md).
enum class FrameFormat { Half, Float };
// "half" / "float"; InvalidArgument names the option otherwise.
Result<FrameFormat> parse_frame_format(const std::string& name);
const char* frame_format_name(FrameFormat f);

struct FrameRendererOptions {
  // Drop faces whose outward side (upload_container winds every face
  // outward) points away from the camera, as the decode does.
  bool cull_back_faces = false;
  FrameFormat format = FrameFormat::Half;
  // Each frame clears and renders only the union of its mesh's screen
  // rectangle and the previous frame's (the pixels the previous frame may
  // have drawn); off: the whole target every frame.
  bool clear_object_rect = true;
  // SPIR-V of a variant of shaders/shade.frag with the same interface, for
  // a benchmark that times what each part of the shader costs
  // (bench_draw_variants); empty: the built-in shader.
  std::vector<uint32_t> fragment_spirv;
};

class FrameRenderer {
 public:
  static Result<std::unique_ptr<FrameRenderer>> create(const Context& ctx, const GpuContainer& gpu, uint32_t width,
                                                       uint32_t height, const FrameRendererOptions& options);
  // `scale` in (0, 1]: the frame renders into the top-left
  // round(scale × size) pixels of the target (the governor's resolution
  // scale, runtime/frame_governor.h); read_color and the window's blit
  // stretch them to the full size.
  Status set_uniforms(const gpu::FrameUniforms& u, double scale = 1.0);
  // The render pass over the rectangle set_uniforms chose; the pixels
  // outside it keep the background the target was cleared to.
  void record(VkCommandBuffer cb);
  // The rectangle the last record() cleared and rendered.
  PixelRect render_area() const { return area_; }
  // The pixels the last frame rendered: the top-left corner of the target.
  uint32_t rendered_width() const { return scaled_w_; }
  uint32_t rendered_height() const { return scaled_h_; }
  // The colour target as linear RGB, or RGBA with alpha = 1 where a face
  // was drawn (after the frame finished), at the target's full size (a
  // scaled frame upscaled bilinearly).
  Result<ImageF> read_color(bool with_coverage = false) const;
  // Draw calls per frame: 1, or the mesh chunks (GpuContainer::mesh_chunks).
  size_t mesh_parts() const { return sets_.size(); }
  // The colour target itself (GENERAL layout once a frame has finished).
  const Image& color_target() const { return color_; }

 private:
  FrameRenderer(const Context& ctx, const GpuContainer& gpu) : ctx_(ctx), gpu_(gpu) {}
  Status create_targets(uint32_t width, uint32_t height);
  Status create_render_pass();
  Status create_framebuffer();  // over the targets, with their first layouts
  Status create_pipeline();
  Status create_descriptors();
  // The buffers mesh.vert reads for one mesh part (the whole mesh, or a
  // chunk of it: GpuContainer::mesh_chunks).
  struct MeshBindings {
    VkBuffer positions, normals, indices, corner_uvs, origins, sides;
    uint32_t face_count;
  };
  Status add_mesh_set(const MeshBindings& m);
  // Builds the pipeline for `slots` residual slots and `lights` lights
  // unless it exists (shade.frag RESIDUAL_SLOTS, LIGHT_COUNT).
  Status ensure_pipeline(uint32_t slots, uint32_t lights);
  const Context& ctx_;
  const GpuContainer& gpu_;
  uint32_t width_ = 0, height_ = 0;
  uint32_t scaled_w_ = 0, scaled_h_ = 0;  // the viewport of the last frame
  FrameRendererOptions options_;
  PixelRect area_, last_drawn_;  // last_drawn_ starts as the whole target
  PixelRect drawn_;              // this frame's mesh rectangle (set_uniforms)
  VkFormat color_format_ = VK_FORMAT_R16G16B16A16_SFLOAT;
  Image color_, depth_;
  Buffer uniforms_;
  VkOwner<VkRenderPass> pass_;
  VkOwner<VkFramebuffer> framebuffer_;
  VkOwner<VkDescriptorSetLayout> set_layout_;
  VkOwner<VkPipelineLayout> layout_;
  VkOwner<VkShaderModule> vertex_shader_, fragment_shader_;
  // [k][n]: sums k + 1 residual slots over n lights; built on first use.
  VkOwner<VkPipeline> pipelines_[kResidualSlots][WTEX_MAX_LIGHTS + 1];
  uint32_t residual_slots_ = 1;  // set by set_uniforms
  uint32_t light_count_ = 1;     // set by set_uniforms
  // One descriptor set (and its pool) and draw call per mesh part.
  struct MeshSet {
    VkOwner<VkDescriptorPool> pool;
    VkDescriptorSet set = VK_NULL_HANDLE;
    uint32_t face_count = 0;
  };
  std::vector<MeshSet> sets_;
};

}  // namespace wtex::runtime
