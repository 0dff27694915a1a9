#include "runtime/viewer.h"

#include <algorithm>
#include <cstring>
#include <numeric>

#include "common/decode/block_decoder.h"
#include "runtime/vk_object.h"

namespace wtex::runtime {

gpu::FrameUniforms frame_uniforms(const ViewSetup& v, const container::ContainerView& c, const decode::Lobe& lobe,
                                  RenderMode mode) {
  gpu::FrameUniforms u{};
  const double W = v.width, H = v.height;  // >= 1
  const double n = v.near_plane, f = v.far_plane;  // 0 < n < f (setup_view)
  // Camera (OpenCV) -> Vulkan clip: u = fx x/z + cx maps to x_ndc = 2u/W − 1,
  // Vulkan's y axis already points down, depth goes to [0, 1].
  const double proj[16] = {2 * v.fx / W, 0, 2 * v.cx / W - 1, 0,          //
                           0, 2 * v.fy / H, 2 * v.cy / H - 1, 0,          //
                           0, 0, f / (f - n), -f * n / (f - n),           //
                           0, 0, 1, 0};
  for (int r = 0; r < 4; ++r)
    for (int col = 0; col < 4; ++col) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += proj[r * 4 + k] * v.pose[k * 4 + col];
      u.view_proj.m[col * 4 + r] = static_cast<float>(s);
    }
  u.camera_position = {float(v.camera_position[0]), float(v.camera_position[1]), float(v.camera_position[2]), 1};
  u.light_count = static_cast<uint32_t>(std::min<size_t>(v.lights.size(), WTEX_MAX_LIGHTS));  // setup_view refuses more
  for (uint32_t i = 0; i < u.light_count; ++i) {
    const FrameLight& l = v.lights[i];
    u.light_position[i] = {float(l.position[0]), float(l.position[1]), float(l.position[2]), 1};
    u.light_intensity[i] = {float(l.intensity[0]), float(l.intensity[1]), float(l.intensity[2]), 0};
  }
  u.ks = {lobe.ks[0], lobe.ks[1], lobe.ks[2], 0};
  u.sigma = lobe.sigma;
  u.eta = lobe.fresnel_ior;
  u.mode = static_cast<uint32_t>(mode);
  static_assert(static_cast<uint32_t>(RenderMode::Specular) == WTEX_MODE_SPECULAR);
  u.atlas_width = c.atlas.width;
  u.atlas_height = c.atlas.height;
  u.patch_size = c.atlas.patch_size;
  return u;
}

Result<std::unique_ptr<Viewer>> Viewer::open(const Context& ctx, const std::filesystem::path& path,
                                             const ViewerOptions& options, const ViewerBenchOptions& bench) {
  std::unique_ptr<Viewer> v(new Viewer(ctx, options, bench));
  auto c = container::read_container(path);
  if (!c) return c.error();
  v->container_ = std::move(c.value());
  WTEX_TRY(v->upload(path));
  if (ctx.timestamp_period_ns() > 0) {
    VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qi.queryCount = 2;
    VkQueryPool pool;
    WTEX_VK(vkCreateQueryPool(ctx.device(), &qi, nullptr, &pool), "vkCreateQueryPool");
    v->queries_ = own(ctx, pool, "frame timestamps");
  }
  return v;
}

Status Viewer::upload(const std::filesystem::path& path) {
  UploadOptions up;
  up.alias_residual = bench_.alias_residual_atlas;
  up.coefficient_binding_bytes = bench_.coefficient_binding_bytes;
  up.atlas_binding_bytes = bench_.atlas_binding_bytes;
  up.mesh_binding_bytes = bench_.mesh_binding_bytes;
  const auto& coefficients = container_.view().coefficients;
  up.raw_coefficients =
      coefficients && ResidualDecoder::reads_raw_coefficients(*coefficients, bench_.group_entries_by_sample);
  auto g = upload_container(ctx_, container_.view(), path.string(), up);
  if (!g) return g.error();
  gpu_.emplace(std::move(g.value()));
  if (bench_.shader_bilinear) gpu_->linear_filter = false;  // FrameRenderer reads it when created
  if (!gpu_->has_residual) return ok_status();
  DecoderOptions d_options;
  d_options.group_by_sample = bench_.group_entries_by_sample;
  d_options.precision = options_.precision;
  d_options.binding_bytes = bench_.coefficient_binding_bytes;
  auto d = ResidualDecoder::create(ctx_, *gpu_, container_.view(), d_options);
  if (!d) return make_error(d.error().code(), path.string() + ": " + d.error().detail());
  decoder_ = std::move(d.value());
  WTEX_TRY(decoder_->set_budget(options_.budget));
  const bool subsets = decoder_->decodes_block_subsets();
  if (options_.cull_back_faces && subsets) culling_.emplace(container_.view());
  // One grid sample per slot needs a decode that writes every slot.
  slots_ = AtlasSlots(gpu_->block_count, bench_.sample_slots && decoder_->slot_count() >= kResidualSlots);
  return ok_status();
}

Viewer::~Viewer() {
  // The objects that use the container's buffers go first.
  renderer_.reset();
  decoder_.reset();
  gpu_.reset();
}

std::string Viewer::decode_path() const { return decoder_ ? decoder_->describe() : "none"; }

std::string Viewer::atlas_writes() const {
  if (!decoder_) return "none";
  return gpu_->residual_aliased ? "buffer stores (packed linear atlas)" : "imageStore";
}

std::string Viewer::draw_lookup() const {
  return gpu_->linear_filter ? "sampler bilinear (one filtered fetch per image)" : "shader bilinear (4 texelFetch per image)";
}

Status Viewer::set_budget(double fraction) {
  options_.budget = fraction;
  slots_.forget_all();
  if (decoder_) return decoder_->set_budget(fraction);
  return ok_status();
}

Result<double> Viewer::submit_timed(const std::function<void(VkCommandBuffer)>& work) {
  const VkQueryPool queries = queries_;
  WTEX_TRY(ctx_.submit_and_wait([&](VkCommandBuffer cb) {
    if (queries) {
      vkCmdResetQueryPool(cb, queries, 0, 2);
      vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries, 0);
    }
    work(cb);
    if (queries) vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries, 1);
  }));
  if (!queries) return 0.0;
  uint64_t t[2] = {};
  WTEX_VK(vkGetQueryPoolResults(ctx_.device(), queries, 0, 2, sizeof(t), t, sizeof(uint64_t),
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
          "vkGetQueryPoolResults");
  return double(t[1] - t[0]) * ctx_.timestamp_period_ns() * 1e-6;
}

Result<double> Viewer::submit_decode_timed() {
  return submit_timed([&](VkCommandBuffer cb) { decoder_->record(cb); });
}

std::vector<uint32_t> Viewer::visible_blocks(const ViewSetup& view) const {
  if (culling_) return culling_->visible_blocks(view, bench_.frustum_culling);
  std::vector<uint32_t> all(gpu_->block_count);
  std::iota(all.begin(), all.end(), 0u);
  return all;
}

bool Viewer::would_decode_new_sample(const ViewSetup& view) const {
  const bool need_residual = options_.mode == RenderMode::Full || options_.mode == RenderMode::Residual;
  if (!decoder_ || !need_residual) return false;
  AtlasSlots trial = slots_;  // the plan changes the slots it runs on
  return trial.plan(view.weights, visible_blocks(view)).new_samples > 0;
}

Status Viewer::run_decode(const SlotDecode& d, FrameTimings& t) {
  auto blocks = decoder_->prepare(d.slot, d.weights, d.blocks);
  if (!blocks) {
    slots_.failed(d.slot);
    return blocks.error();
  }
  t.table_ms += decoder_->last_table_ms();
  auto ms = submit_decode_timed();
  if (!ms) {
    slots_.failed(d.slot);  // part of it may have been written
    return ms.error();
  }
  slots_.decoded(d);
  t.decode_ms += ms.value();
  t.decoded = true;
  ++t.decodes;
  t.decoded_blocks += blocks.value();
  return ok_status();
}

Status Viewer::ensure_renderer(uint32_t width, uint32_t height) {
  if (renderer_ && width == width_ && height == height_) return ok_status();
  renderer_.reset();
  FrameRendererOptions fo;
  fo.cull_back_faces = options_.cull_back_faces;
  fo.format = options_.frame_format;
  fo.clear_object_rect = bench_.clear_object_rect;
  fo.fragment_spirv = bench_.fragment_spirv;
  auto r = FrameRenderer::create(ctx_, *gpu_, width, height, fo);
  if (!r) return r.error();
  renderer_ = std::move(r.value());
  width_ = width;
  height_ = height;
  return ok_status();
}

Status Viewer::set_frame_uniforms(const ViewSetup& view, const std::array<float, kResidualSlots>& weights,
                                  double resolution_scale) {
  gpu::FrameUniforms u = frame_uniforms(view, container_.view(), gpu_->lobe, options_.mode);
  static_assert(kResidualSlots == 2, "one weight per slot in residual_weights.xy");
  u.residual_weights = {weights[0], weights[1], 0, 0};
  slot_weights_ = weights;
  return renderer_->set_uniforms(u, resolution_scale);
}

std::optional<SlotPlan> Viewer::residual_plan(const ViewSetup& view, FrameTimings& t) {
  const bool need_residual = options_.mode == RenderMode::Full || options_.mode == RenderMode::Residual;
  if (!decoder_ || !need_residual) return std::nullopt;
  SlotPlan plan = slots_.plan(view.weights, visible_blocks(view));
  t.new_samples = plan.new_samples;
  return plan;
}

Result<FrameTimings> Viewer::render(const ViewSetup& view, double resolution_scale) {
  WTEX_TRY(ensure_renderer(view.width, view.height));
  FrameTimings t;
  std::array<float, kResidualSlots> weights{};
  if (const auto plan = residual_plan(view, t)) {
    for (const SlotDecode& d : plan->decodes) WTEX_TRY(run_decode(d, t));
    weights = plan->draw_weights;
  }
  WTEX_TRY(set_frame_uniforms(view, weights, resolution_scale));
  t.resolution_scale = resolution_scale;
  auto draw = submit_timed([&](VkCommandBuffer cb) { renderer_->record(cb); });
  if (!draw) return draw.error();
  t.draw_ms = draw.value();
  t.frame_ms = t.decode_ms + t.draw_ms;
  return t;
}

Result<ImageF> Viewer::read_frame(bool with_coverage) const {
  if (!renderer_) return make_error(ErrorCode::InvalidArgument, "no frame was rendered");
  return renderer_->read_color(with_coverage);
}

Result<std::vector<float>> Viewer::read_residual_atlas() const {
  const Image& atlas = gpu_->residual;
  const bool packed = gpu_->residual_aliased;
  auto bytes = read_image(ctx_, atlas, packed ? 16 : 4, VK_IMAGE_LAYOUT_GENERAL);
  if (!bytes) return bytes.error();
  const size_t texels = size_t(atlas.width) * atlas.height;
  std::vector<float> layers(bytes->size() / 4);
  std::memcpy(layers.data(), bytes->data(), bytes->size());
  // Channel-major (3 layers of width*height) whichever layout the atlas has:
  // packed, slot k's texel i holds the channels at 4 (k texels + i) + c;
  // tiled, channel c of slot k is layer 3k + c.
  std::vector<float> out(3 * texels, 0.0f);
  for (uint32_t k = 0; k < kResidualSlots; ++k) {
    const float w = slot_weights_[k];
    if (w == 0.0f) continue;
    for (size_t c = 0; c < 3; ++c)
      for (size_t i = 0; i < texels; ++i)
        out[c * texels + i] += w * (packed ? layers[4 * (k * texels + i) + c] : layers[(3 * k + c) * texels + i]);
  }
  return out;
}

Result<std::pair<double, double>> Viewer::decode_all_samples() {
  if (!decoder_) return make_error(ErrorCode::InvalidArgument, "the container has no residual to decode");
  auto block = decode::BlockDecoder::make(*container_.view().coefficients);
  if (!block) return block.error();
  uint32_t grid_size = 1;  // original sampling-grid points
  for (size_t a = 2; a < block->spec().shape.size(); ++a) grid_size *= static_cast<uint32_t>(block->spec().shape[a]);
  slots_.forget_all();  // slot 0 is overwritten sample after sample
  double gpu_ms = 0, cpu_ms = 0;
  for (uint32_t g = 0; g < grid_size; ++g) {
    // Every patch, no culling.
    auto prepared = decoder_->prepare(0, {{g, 1.0f}}, std::nullopt);
    if (!prepared) return prepared.error();
    cpu_ms += decoder_->last_table_ms();
    auto ms = submit_decode_timed();
    if (!ms) return ms.error();
    gpu_ms += ms.value();
  }
  return std::make_pair(gpu_ms, cpu_ms);
}

}  // namespace wtex::runtime
