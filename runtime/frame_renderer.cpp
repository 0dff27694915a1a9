#include "runtime/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "runtime/frame_upscale.h"

#include "common/container/float16.h"
#include "runtime/pipeline_util.h"
#include "runtime/vk_object.h"
#include "wtex_shaders/mesh_vert.h"
#include "wtex_shaders/shade_frag.h"

namespace wtex::runtime {

namespace {
constexpr VkShaderStageFlags kVF = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr BindingSpec kBindings[] = {
    {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kVF},
    {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
    {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
    {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
    {4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
    {5, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},  // patch origins, per face
    {6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
    {7, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
    {8, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},  // patch sides, per face (mixed atlases)
};
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
}  // namespace

Result<FrameFormat> parse_frame_format(const std::string& name) {
  if (name == "half") return FrameFormat::Half;
  if (name == "float") return FrameFormat::Float;
  return make_error(ErrorCode::InvalidArgument, "unknown --frame-format '" + name + "' (half, float)");
}

const char* frame_format_name(FrameFormat f) { return f == FrameFormat::Half ? "half" : "float"; }

Result<std::unique_ptr<FrameRenderer>> FrameRenderer::create(const Context& ctx, const GpuContainer& gpu,
                                                             uint32_t width, uint32_t height,
                                                             const FrameRendererOptions& options) {
  std::unique_ptr<FrameRenderer> r(new FrameRenderer(ctx, gpu));
  r->options_ = options;
  r->color_format_ =
      options.format == FrameFormat::Half ? VK_FORMAT_R16G16B16A16_SFLOAT : VK_FORMAT_R32G32B32A32_SFLOAT;
  WTEX_TRY(r->create_targets(width, height));
  WTEX_TRY(r->create_descriptors());
  WTEX_TRY(r->create_pipeline());
  return r;
}

Status FrameRenderer::create_targets(uint32_t width, uint32_t height) {
  width_ = width;
  height_ = height;
  scaled_w_ = width;
  scaled_h_ = height;
  auto c = create_image(ctx_,
                        {width, height, 1, color_format_,
                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT},
                        "frame colour target");
  if (!c) return c.error();
  color_ = std::move(c.value());
  auto d = create_image(ctx_,
                        {width, height, 1, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                         VK_IMAGE_ASPECT_DEPTH_BIT},
                        "frame depth target");
  if (!d) return d.error();
  depth_ = std::move(d.value());
  WTEX_TRY(create_render_pass());
  WTEX_TRY(create_framebuffer());
  last_drawn_ = full_rect(width, height);
  area_ = drawn_ = last_drawn_;
  return ok_status();
}

Status FrameRenderer::create_render_pass() {
  VkAttachmentDescription att[2]{};
  att[0].format = color_format_;
  att[0].samples = VK_SAMPLE_COUNT_1_BIT;
  att[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  att[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  // Not UNDEFINED: the pass clears only its render area (the mesh's screen
  // rectangle, record()), and the pixels outside must keep the background.
  // GENERAL so read_image can copy from it without knowing the pass.
  att[0].initialLayout = VK_IMAGE_LAYOUT_GENERAL;
  att[0].finalLayout = VK_IMAGE_LAYOUT_GENERAL;
  att[1] = att[0];
  att[1].format = kDepthFormat;
  // Depth outside the render area is never tested (no fragment lies there).
  att[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att[1].initialLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  att[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  VkAttachmentReference cref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkAttachmentReference dref{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &cref;
  sub.pDepthStencilAttachment = &dref;
  VkSubpassDependency deps[2]{};
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                         VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT;
  deps[0].srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                          VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rp.attachmentCount = 2;
  rp.pAttachments = att;
  rp.subpassCount = 1;
  rp.pSubpasses = &sub;
  rp.dependencyCount = 2;
  rp.pDependencies = deps;
  VkDevice dev = ctx_.device();
  VkRenderPass pass;
  WTEX_VK(vkCreateRenderPass(dev, &rp, nullptr, &pass), "vkCreateRenderPass");
  pass_ = own(ctx_, pass, "draw render pass");
  return ok_status();
}

Status FrameRenderer::create_framebuffer() {
  VkImageView views[2] = {color_.view, depth_.view};
  VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fb.renderPass = pass_;
  fb.attachmentCount = 2;
  fb.pAttachments = views;
  fb.width = width_;
  fb.height = height_;
  fb.layers = 1;
  VkFramebuffer f;
  WTEX_VK(vkCreateFramebuffer(ctx_.device(), &fb, nullptr, &f), "vkCreateFramebuffer");
  framebuffer_ = own(ctx_, f, "draw framebuffer");
  // The layouts the pass starts from; the first frame clears the whole
  // target (last_drawn_), so the undefined contents never show.
  WTEX_TRY(ctx_.submit_and_wait([&](VkCommandBuffer cb) {
    image_barrier(cb, color_.image, 1, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, 0,
                  VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                  VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT);
    image_barrier(cb, depth_.image, 1, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, 0,
                  VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                  VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
  }));
  return ok_status();
}

Status FrameRenderer::create_descriptors() {
  auto ub = create_buffer(ctx_, sizeof(gpu::FrameUniforms),
                          VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "frame uniforms");
  if (!ub) return ub.error();
  uniforms_ = std::move(ub.value());
  auto sl = create_set_layout(ctx_, kBindings, "draw set layout");
  if (!sl) return sl.error();
  set_layout_ = std::move(sl.value());
  if (gpu_.mesh_chunks.empty())
    return add_mesh_set({gpu_.positions.buffer, gpu_.normals.buffer, gpu_.indices.buffer, gpu_.corner_uvs.buffer,
                         gpu_.origins.buffer, gpu_.sides.buffer, gpu_.face_count});
  for (const GpuMeshChunk& c : gpu_.mesh_chunks)
    WTEX_TRY(add_mesh_set({c.positions.buffer, c.normals.buffer, c.indices.buffer, c.corner_uvs.buffer,
                           c.origins.buffer, c.sides.buffer, c.face_count}));
  return ok_status();
}

Status FrameRenderer::add_mesh_set(const MeshBindings& m) {
  auto set = allocate_set(ctx_, set_layout_, kBindings,
                          "draw descriptors (mesh part " + std::to_string(sets_.size()) + ")");
  if (!set) return set.error();
  const VkDescriptorSet s = set->set;
  sets_.push_back({std::move(set->pool), s, m.face_count});
  write_buffer(ctx_, s, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms_.buffer);
  write_buffer(ctx_, s, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, m.positions);
  write_buffer(ctx_, s, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, m.normals);
  write_buffer(ctx_, s, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, m.indices);
  write_buffer(ctx_, s, 4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, m.corner_uvs);
  write_buffer(ctx_, s, 5, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, m.origins);
  // One side for all faces: mesh.vert reads no side buffer (MIXED_SIDES
  // off), and the origins stand in for it so the binding is valid.
  write_buffer(ctx_, s, 8, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, gpu_.mixed_patch_sides ? m.sides : m.origins);
  // The linear sampler where the device filters both float formats
  // (shade.frag HW_FILTER); texelFetch ignores the sampler otherwise.
  VkSampler sampler = gpu_.linear_filter ? VkSampler(gpu_.linear) : VkSampler(gpu_.nearest);
  write_image(ctx_, s, 6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, gpu_.albedo.view, sampler,
              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  write_image(ctx_, s, 7, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, gpu_.residual.view, sampler,
              VK_IMAGE_LAYOUT_GENERAL);
  return ok_status();
}

Status FrameRenderer::create_pipeline() {
  VkDevice dev = ctx_.device();
  VkDescriptorSetLayout setl = set_layout_;
  VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  li.setLayoutCount = 1;
  li.pSetLayouts = &setl;
  VkPipelineLayout pl;
  WTEX_VK(vkCreatePipelineLayout(dev, &li, nullptr, &pl), "vkCreatePipelineLayout");
  layout_ = own(ctx_, pl, "draw pipeline layout");
  auto vs = create_shader(ctx_, mesh_vert, "mesh.vert");
  if (!vs) return vs.error();
  vertex_shader_ = std::move(vs.value());
  auto fs = options_.fragment_spirv.empty() ? create_shader(ctx_, shade_frag, "shade.frag")
                                            : create_shader(ctx_, options_.fragment_spirv, "shade.frag (benchmark variant)");
  if (!fs) return fs.error();
  fragment_shader_ = std::move(fs.value());
  // The common case (one light) now, so that a device that cannot build the
  // pipelines fails at open, not at the first frame.
  for (uint32_t slots = 1; slots <= kResidualSlots; ++slots) WTEX_TRY(ensure_pipeline(slots, 1));
  return ok_status();
}

// Long because a graphics pipeline is one create-info of many fixed-function
// states; filled in one place, the whole pipeline reads top to bottom.
Status FrameRenderer::ensure_pipeline(uint32_t slots, uint32_t lights) {
  if (slots < 1 || slots > kResidualSlots || lights > WTEX_MAX_LIGHTS)
    return make_error(ErrorCode::InvalidArgument, "draw pipeline for " + std::to_string(slots) + " residual slots and " +
                                                      std::to_string(lights) + " lights: out of range");
  VkOwner<VkPipeline>& pipeline = pipelines_[slots - 1][lights];
  if (pipeline.get() != VK_NULL_HANDLE) return ok_status();
  VkDevice dev = ctx_.device();

  // Only the work the container calls for: no lobe, no residual fetch when absent.
  struct Spec {
    uint32_t lobe;
    VkBool32 has_residual;
    VkBool32 hw_filter;
    uint32_t residual_slots;
    uint32_t light_count;
    VkBool32 packed_residual;
    VkBool32 mixed_sides;
  } spec{WTEX_LOBE_NONE, gpu_.has_residual ? VK_TRUE : VK_FALSE, gpu_.linear_filter ? VK_TRUE : VK_FALSE, slots,
         lights, gpu_.residual_aliased ? VK_TRUE : VK_FALSE, gpu_.mixed_patch_sides ? VK_TRUE : VK_FALSE};
  if (gpu_.lobe.model == container::SpecularModel::SimplifiedTorranceSparrow) spec.lobe = WTEX_LOBE_SIMPLE;
  if (gpu_.lobe.model == container::SpecularModel::TorranceSparrow) spec.lobe = WTEX_LOBE_FULL;
  VkSpecializationMapEntry me[7] = {{0, offsetof(Spec, lobe), sizeof(uint32_t)},
                                    {1, offsetof(Spec, has_residual), sizeof(VkBool32)},
                                    {2, offsetof(Spec, hw_filter), sizeof(VkBool32)},
                                    {3, offsetof(Spec, residual_slots), sizeof(uint32_t)},
                                    {4, offsetof(Spec, light_count), sizeof(uint32_t)},
                                    {5, offsetof(Spec, packed_residual), sizeof(VkBool32)},
                                    {6, offsetof(Spec, mixed_sides), sizeof(VkBool32)}};
  VkSpecializationInfo si{7, me, sizeof(spec), &spec};
  // mesh.vert MIXED_SIDES (its constant 0): each face's side from its own buffer.
  const VkSpecializationMapEntry vme{0, offsetof(Spec, mixed_sides), sizeof(VkBool32)};
  const VkSpecializationInfo vsi{1, &vme, sizeof(spec), &spec};
  VkPipelineShaderStageCreateInfo stages[2]{};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vertex_shader_;
  stages[0].pName = "main";
  stages[0].pSpecializationInfo = &vsi;
  stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fragment_shader_;
  stages[1].pName = "main";
  stages[1].pSpecializationInfo = &si;

  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkViewport vp{0, 0, float(width_), float(height_), 0, 1};
  VkRect2D sc{{0, 0}, {width_, height_}};
  VkPipelineViewportStateCreateInfo vps{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vps.viewportCount = 1;
  vps.pViewports = &vp;
  vps.scissorCount = 1;
  vps.pScissors = &sc;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  // upload_container winds every face outward; with culling off the depth
  // test alone resolves visibility. Outward faces project counter-clockwise
  // in Vulkan's framebuffer (y down) under the OpenCV camera (x right, y
  // down, z forward).
  rs.cullMode = options_.cull_back_faces ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = VK_TRUE;
  ds.depthWriteEnable = VK_TRUE;
  ds.depthCompareOp = VK_COMPARE_OP_LESS;
  VkPipelineColorBlendAttachmentState cba{};
  cba.colorWriteMask = 0xF;
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = 1;
  cb.pAttachments = &cba;
  // The scissor is the frame's render area and the viewport its scaled
  // size (record()).
  const VkDynamicState dynamic[] = {VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_VIEWPORT};
  VkPipelineDynamicStateCreateInfo dyn{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dyn.dynamicStateCount = 2;
  dyn.pDynamicStates = dynamic;
  VkGraphicsPipelineCreateInfo ci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  ci.stageCount = 2;
  ci.pStages = stages;
  ci.pVertexInputState = &vi;
  ci.pInputAssemblyState = &ia;
  ci.pViewportState = &vps;
  ci.pRasterizationState = &rs;
  ci.pMultisampleState = &ms;
  ci.pDepthStencilState = &ds;
  ci.pColorBlendState = &cb;
  ci.pDynamicState = &dyn;
  ci.layout = layout_;
  ci.renderPass = pass_;
  VkPipeline p;
  WTEX_VK(vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &ci, nullptr, &p), "vkCreateGraphicsPipelines");
  pipeline = own(ctx_, p, "draw pipeline (" + std::to_string(slots) + " residual slots, " + std::to_string(lights) +
                              " lights)");
  return ok_status();
}

Status FrameRenderer::set_uniforms(const gpu::FrameUniforms& u, double scale) {
  if (!(scale > 0 && scale <= 1)) return make_error(ErrorCode::InvalidArgument, "resolution scale must be in (0, 1]");
  scaled_w_ = std::clamp(uint32_t(std::lround(scale * width_)), 1u, width_);
  scaled_h_ = std::clamp(uint32_t(std::lround(scale * height_)), 1u, height_);
  // The pipeline that reads as many residual slots as have a weight.
  static_assert(kResidualSlots == 2, "one weight per slot in residual_weights.xy");
  residual_slots_ = u.residual_weights.y != 0.0f ? 2 : 1;
  // One pipeline per number of residual slots the draw sums (three more
  // fetches per slot) and per light count (shade.frag LIGHT_COUNT), so a
  // frame pays only for what it uses. A light count seen for the first time
  // compiles its pipelines here, once, for both slot counts: a window drag
  // that starts blending two slots then does not stall on a compile.
  for (uint32_t slots = 1; slots <= kResidualSlots; ++slots) WTEX_TRY(ensure_pipeline(slots, u.light_count));
  light_count_ = u.light_count;
  // Clear and render only where this frame's mesh can be and where the
  // last frame's was (it may have left pixels there).
  drawn_ = options_.clear_object_rect
               ? project_box(u.view_proj.m, gpu_.bounds_lo, gpu_.bounds_hi, scaled_w_, scaled_h_)
               : full_rect(scaled_w_, scaled_h_);
  area_ = unite(last_drawn_, drawn_);
  std::vector<uint8_t> bytes(sizeof(u));
  std::memcpy(bytes.data(), &u, sizeof(u));
  return update_buffer(ctx_, uniforms_, bytes, "frame uniforms");
}

void FrameRenderer::record(VkCommandBuffer cb) {
  const uint32_t slots = residual_slots_;  // 1 or 2, with its pipeline built (set_uniforms)
  VkClearValue clear[2]{};
  clear[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo bi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  bi.renderPass = pass_;
  bi.framebuffer = framebuffer_;
  // A render area must not be empty: an off-screen mesh that was off-screen
  // last frame too clears one pixel of background.
  const PixelRect a = area_.empty() ? PixelRect{0, 0, 1, 1} : area_;
  const VkRect2D rect{{int32_t(a.x0), int32_t(a.y0)}, {a.x1 - a.x0, a.y1 - a.y0}};
  bi.renderArea = rect;
  bi.clearValueCount = 2;
  bi.pClearValues = clear;
  vkCmdBeginRenderPass(cb, &bi, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_[slots - 1][light_count_]);
  vkCmdSetScissor(cb, 0, 1, &rect);
  const VkViewport vp{0, 0, float(scaled_w_), float(scaled_h_), 0, 1};
  vkCmdSetViewport(cb, 0, 1, &vp);
  // One set per mesh part (GpuContainer::mesh_chunks), in face order.
  for (const MeshSet& m : sets_) {
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &m.set, 0, nullptr);
    vkCmdDraw(cb, 3 * m.face_count, 1, 0, 0);
  }
  vkCmdEndRenderPass(cb);
  last_drawn_ = drawn_;
}

Result<ImageF> FrameRenderer::read_color(bool with_coverage) const {
  const bool half = color_format_ == VK_FORMAT_R16G16B16A16_SFLOAT;
  auto bytes = read_image(ctx_, color_, half ? 8 : 16, VK_IMAGE_LAYOUT_GENERAL);
  if (!bytes) return bytes.error();
  const int ch = with_coverage ? 4 : 3;
  ImageF img(int(width_), int(height_), ch);
  if (half) {
    const uint16_t* p = reinterpret_cast<const uint16_t*>(bytes->data());
    for (size_t i = 0; i < img.pixel_count(); ++i)
      for (int k = 0; k < ch; ++k) img.data[ch * i + k] = container::float16_value(p[4 * i + k]);
  } else {
    const float* p = reinterpret_cast<const float*>(bytes->data());
    for (size_t i = 0; i < img.pixel_count(); ++i)
      for (int k = 0; k < ch; ++k) img.data[ch * i + k] = p[4 * i + k];
  }
  if (scaled_w_ == width_ && scaled_h_ == height_) return img;
  return upscale_bilinear(img, int(scaled_w_), int(scaled_h_), int(width_), int(height_));
}

}  // namespace wtex::runtime
