#include "runtime/viewer.h"

#include <algorithm>
#include <cstring>
#include <numeric>

#include "common/decode/block_decoder.h"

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

Result<std::unique_ptr<Viewer>> Viewer::open(const std::filesystem::path& path, const ViewerOptions& options) {
  std::unique_ptr<Viewer> v(new Viewer());
  v->options_ = options;
  auto c = container::read_container(path);
  if (!c) return c.error();
  v->container_ = std::move(c.value());
  auto ctx = Context::create(options.context);
  if (!ctx) return ctx.error();
  v->ctx_ = std::move(ctx.value());
  UploadOptions up;
  up.alias_residual = options.alias_residual_atlas;
  up.coefficient_binding_bytes = options.coefficient_binding_bytes;
  up.atlas_binding_bytes = options.atlas_binding_bytes;
  const auto& coefficients = v->container_.view().coefficients;
  up.raw_coefficients =
      coefficients && ResidualDecoder::reads_raw_coefficients(*coefficients, options.group_entries_by_sample);
  auto g = upload_container(*v->ctx_, v->container_.view(), path.string(), up);
  if (!g) return g.error();
  v->gpu_.emplace(std::move(g.value()));
  if (options.shader_bilinear) v->gpu_->linear_filter = false;  // FrameRenderer reads it when created
  if (v->gpu_->has_residual) {
    auto d = ResidualDecoder::create(*v->ctx_, *v->gpu_, v->container_.view(), options.group_entries_by_sample,
                                     options.precision, options.coefficient_binding_bytes);
    if (!d) return make_error(d.error().code(), path.string() + ": " + d.error().detail());
    v->decoder_ = std::move(d.value());
    WTEX_TRY(v->decoder_->set_budget(options.budget));
    if (options.cull_back_faces && v->decoder_->separable()) v->culling_.emplace(v->container_.view());
  }
  if (v->ctx_->timestamp_period_ns() > 0) {
    VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qi.queryCount = 2;
    WTEX_VK(vkCreateQueryPool(v->ctx_->device(), &qi, nullptr, &v->queries_), "vkCreateQueryPool");
  }
  return v;
}

Viewer::~Viewer() {
  renderer_.reset();
  decoder_.reset();
  gpu_.reset();
  if (queries_ && ctx_) vkDestroyQueryPool(ctx_->device(), queries_, nullptr);
}

std::string Viewer::decode_path() const {
  if (!decoder_) return "none";
  if (!decoder_->separable()) return "mallat (n-D table)";
  return std::string("separable (") + (decoder_->unrolled() ? "unrolled" : "loop") + ", " +
         (decoder_->grouped() ? "grouped" : "raw entries") +
         (decoder_->precision() == DecodePrecision::Fp16 ? ", fp16" : "") +
         (decoder_->entry_chunk_count() > 1 ? ", " + std::to_string(decoder_->entry_chunk_count()) + " bindings" : "") +
         ")";
}

std::string Viewer::atlas_writes() const {
  if (!decoder_) return "none";
  return gpu_->residual_aliased ? "buffer stores (packed linear atlas)" : "imageStore";
}

std::string Viewer::draw_lookup() const {
  return gpu_->linear_filter ? "sampler bilinear (one filtered fetch per image)" : "shader bilinear (4 texelFetch per image)";
}

Status Viewer::set_budget(double fraction) {
  options_.budget = fraction;
  forget_slots();
  if (decoder_) return decoder_->set_budget(fraction);
  return ok_status();
}

void Viewer::forget_slots() {
  for (AtlasSlot& s : slots_) s = AtlasSlot{};
}

Result<double> Viewer::submit_timed(const std::function<void(VkCommandBuffer)>& work) {
  WTEX_TRY(ctx_->submit_and_wait([&](VkCommandBuffer cb) {
    if (queries_) {
      vkCmdResetQueryPool(cb, queries_, 0, 2);
      vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries_, 0);
    }
    work(cb);
    if (queries_) vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries_, 1);
  }));
  if (!queries_) return 0.0;
  uint64_t t[2] = {};
  WTEX_VK(vkGetQueryPoolResults(ctx_->device(), queries_, 0, 2, sizeof(t), t, sizeof(uint64_t),
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
          "vkGetQueryPoolResults");
  return double(t[1] - t[0]) * ctx_->timestamp_period_ns() * 1e-6;
}

Result<double> Viewer::submit_decode_timed() {
  return submit_timed([&](VkCommandBuffer cb) { decoder_->record(cb); });
}

Status Viewer::decode_into(AtlasSlot& slot, uint32_t index, const std::vector<decode::GridWeight>& weights,
                           const std::vector<uint32_t>& visible, FrameTimings& t) {
  const uint32_t blocks = gpu_->block_count;
  if (slot.decoded.size() != blocks) slot.decoded.assign(blocks, 0);
  std::vector<uint32_t> missing;
  for (uint32_t b : visible)
    if (!slot.decoded[b]) missing.push_back(b);
  if (missing.empty()) return ok_status();
  WTEX_TRY(decoder_->set_slot(index));
  // The Mallat path decodes every block (and clears slot 0 first).
  if (decoder_->separable()) WTEX_TRY(decoder_->set_decode_list(missing));
  WTEX_TRY(decoder_->set_view(weights));
  t.table_ms += decoder_->last_table_ms();
  auto ms = submit_decode_timed();
  if (!ms) {
    slot = AtlasSlot{};  // part of it may have been written
    return ms.error();
  }
  t.decode_ms += ms.value();
  for (uint32_t b : missing) slot.decoded[b] = 1;
  t.decoded = true;
  ++t.decodes;
  t.decoded_blocks += decoder_->separable() ? missing.size() : blocks;
  return ok_status();
}

Result<FrameTimings> Viewer::render(const ViewSetup& view) {
  if (!renderer_ || view.width != width_ || view.height != height_) {
    renderer_.reset();
    FrameRendererOptions fo;
    fo.cull_back_faces = options_.cull_back_faces;
    fo.format = options_.frame_format;
    fo.clear_object_rect = options_.clear_object_rect;
    fo.fragment_spirv = options_.fragment_spirv;
    auto r = FrameRenderer::create(*ctx_, *gpu_, view.width, view.height, fo);
    if (!r) return r.error();
    renderer_ = std::move(r.value());
    width_ = view.width;
    height_ = view.height;
  }
  FrameTimings t;
  float weights[kResidualSlots] = {};
  const bool need_residual = options_.mode == RenderMode::Full || options_.mode == RenderMode::Residual;
  if (decoder_ && need_residual) {
    std::vector<uint32_t> visible;
    if (culling_) {
      visible = culling_->visible_blocks(view.camera_position);
    } else {
      visible.resize(gpu_->block_count);
      std::iota(visible.begin(), visible.end(), 0u);
    }
    std::vector<decode::GridWeight> used;  // a weight of 0 needs no slot
    for (const decode::GridWeight& w : view.weights)
      if (w.weight != 0.0f) used.push_back(w);
    // Per-sample slots, except for a view that lands where no slot holds
    // either of its samples (a jump): its blend in one decode, as fast as a
    // view can be shown there. If the view then moves between the same two
    // samples, they are decoded apart and the slots take over.
    const AtlasSlot& s0 = slots_[0];
    const bool same_blend = s0.holds == AtlasSlot::Holds::Blend && s0.blend.size() == view.weights.size() &&
                            std::equal(view.weights.begin(), view.weights.end(), s0.blend.begin(),
                                       [](auto& a, auto& b) { return a.flat_index == b.flat_index && a.weight == b.weight; });
    bool held = false, blend_of_these = s0.holds == AtlasSlot::Holds::Blend;
    for (const decode::GridWeight& w : used) {
      for (const AtlasSlot& s : slots_) held |= s.holds == AtlasSlot::Holds::Sample && s.sample == w.flat_index;
      blend_of_these &= std::any_of(s0.blend.begin(), s0.blend.end(),
                                    [&](const decode::GridWeight& b) { return b.flat_index == w.flat_index; });
    }
    const bool jump = used.size() > 1 && !held && !blend_of_these;
    if (options_.sample_slots && decoder_->separable() && !used.empty() && used.size() <= kResidualSlots &&
        !same_blend && !jump) {
      // One sample per slot: keep the slots that hold a sample the view
      // uses, give the others to the samples no slot holds yet.
      int slot_of[kResidualSlots] = {-1, -1};
      bool taken[kResidualSlots] = {};
      for (size_t i = 0; i < used.size(); ++i)
        for (uint32_t k = 0; k < kResidualSlots; ++k)
          if (!taken[k] && slots_[k].holds == AtlasSlot::Holds::Sample && slots_[k].sample == used[i].flat_index) {
            slot_of[i] = int(k);
            taken[k] = true;
            break;
          }
      for (size_t i = 0; i < used.size(); ++i) {
        if (slot_of[i] >= 0) continue;
        for (uint32_t k = 0; k < kResidualSlots; ++k)
          if (!taken[k]) {
            slot_of[i] = int(k);
            taken[k] = true;
            slots_[k] = AtlasSlot{AtlasSlot::Holds::Sample, used[i].flat_index, {}, {}};
            ++t.new_samples;
            break;
          }
      }
      for (size_t i = 0; i < used.size(); ++i) {
        const uint32_t k = uint32_t(slot_of[i]);  // used.size() <= kResidualSlots: every sample got a slot
        WTEX_TRY(decode_into(slots_[k], k, {{used[i].flat_index, 1.0f}}, visible, t));
        weights[k] = used[i].weight;
      }
    } else {
      // The view's blend in slot 0, decoded again when the weights change.
      AtlasSlot& s = slots_[0];
      if (!same_blend) {
        s = AtlasSlot{AtlasSlot::Holds::Blend, 0, view.weights, {}};
        ++t.new_samples;
      }
      WTEX_TRY(decode_into(s, 0, view.weights, visible, t));
      weights[0] = 1.0f;
    }
  }
  gpu::FrameUniforms u = frame_uniforms(view, container_.view(), gpu_->lobe, options_.mode);
  u.residual_weights = {weights[0], weights[1], 0, 0};
  std::copy(weights, weights + kResidualSlots, slot_weights_);
  WTEX_TRY(renderer_->set_uniforms(u));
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
  auto bytes = read_image(*ctx_, atlas, packed ? 16 : 4, VK_IMAGE_LAYOUT_GENERAL);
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
  if (decoder_->separable()) WTEX_TRY(decoder_->set_decode_list(std::nullopt));  // every patch, no culling
  forget_slots();  // slot 0 is overwritten sample after sample
  WTEX_TRY(decoder_->set_slot(0));
  double gpu_ms = 0, cpu_ms = 0;
  for (uint32_t g = 0; g < grid_size; ++g) {
    WTEX_TRY(decoder_->set_view({{g, 1.0f}}));
    cpu_ms += decoder_->last_table_ms();
    auto ms = submit_decode_timed();
    if (!ms) return ms.error();
    gpu_ms += ms.value();
  }
  return std::make_pair(gpu_ms, cpu_ms);
}

}  // namespace wtex::runtime
