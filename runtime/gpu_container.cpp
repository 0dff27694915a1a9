#include "runtime/gpu_container.h"

#include <algorithm>
#include <utility>

#include "runtime/mesh_chunks.h"
#include "runtime/patch_culling.h"
#include "runtime/vk_object.h"

namespace wtex::runtime {

namespace {
constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

Result<VkOwner<VkSampler>> make_sampler(const Context& ctx, VkFilter filter, const std::string& name) {
  VkSamplerCreateInfo ci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  ci.magFilter = ci.minFilter = filter;
  ci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  ci.addressModeU = ci.addressModeV = ci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  VkSampler s;
  WTEX_VK(vkCreateSampler(ctx.device(), &ci, nullptr, &s), "vkCreateSampler");
  return own(ctx, s, name);
}

bool filters_linearly(const Context& ctx, VkFormat format) {
  VkFormatProperties p;
  vkGetPhysicalDeviceFormatProperties(ctx.physical(), format, &p);
  return (p.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT) != 0;
}
}  // namespace

namespace {
constexpr VkImageUsageFlags kResidualUsage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                             VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

// Formats of the two residual atlas layouts (GpuContainer::residual).
constexpr VkFormat kPackedFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kTiledFormat = VK_FORMAT_R32_SFLOAT;

// A CPU device whose LINEAR RGBA32F images can be sampled with linear
// filtering, stored to and copied, with a layer per slot, each small enough
// for one storage binding (the decode binds one slot's texels at a time).
bool can_alias_residual(const Context& ctx, uint32_t w, uint32_t h, uint64_t binding_bytes) {
  if (ctx.properties().deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU) return false;
  VkFormatProperties fp{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical(), kPackedFormat, &fp);
  const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                                    VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT |
                                    VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  if ((fp.linearTilingFeatures & need) != need) return false;
  VkImageFormatProperties p{};
  if (vkGetPhysicalDeviceImageFormatProperties(ctx.physical(), kPackedFormat, VK_IMAGE_TYPE_2D,
                                               VK_IMAGE_TILING_LINEAR, kResidualUsage, 0, &p) != VK_SUCCESS)
    return false;
  // A slot's rows, with up to 256 bytes of padding each; the layout's own
  // figures are checked once the image exists (alias_residual_texels).
  const uint64_t slot_bytes = (uint64_t(w) * 16 + 256) * h;
  return p.maxArrayLayers >= kResidualSlots && w <= p.maxExtent.width && h <= p.maxExtent.height &&
         slot_bytes <= binding_bytes;
}

// The aliasing buffer and the texel addressing of a LINEAR residual atlas;
// Unsupported when the layout is not in whole floats, a slot exceeds a
// binding or does not start at a storage-buffer offset the device allows.
Status alias_residual_texels(const Context& ctx, GpuContainer& g, uint64_t binding_bytes) {
  VkSubresourceLayout l[kResidualSlots]{};
  for (uint32_t k = 0; k < kResidualSlots; ++k) {
    VkImageSubresource sub{VK_IMAGE_ASPECT_COLOR_BIT, 0, k};
    vkGetImageSubresourceLayout(ctx.device(), g.residual.image, &sub, &l[k]);
  }
  static_assert(kResidualSlots == 2, "one layer pitch between the two slots");
  const uint64_t layer_pitch = l[1].offset - l[0].offset;  // arrayPitch, as the layers are laid out
  if (l[0].rowPitch % 4 || l[1].offset <= l[0].offset)
    return make_error(ErrorCode::Unsupported, "the residual atlas's linear layout is not in whole floats");
  const uint64_t align = std::max<uint64_t>(ctx.properties().limits.minStorageBufferOffsetAlignment, 1);
  if (l[0].offset % align || layer_pitch % align)
    return make_error(ErrorCode::Unsupported, "the residual atlas's layers do not start at storage-buffer offsets "
                                              "(minStorageBufferOffsetAlignment " + std::to_string(align) + ")");
  const uint64_t window = l[0].rowPitch * g.residual.height;  // one slot's rows
  if (window > binding_bytes || window > layer_pitch)
    return make_error(ErrorCode::Unsupported, "a residual atlas slot exceeds one storage binding");
  // The decode picks the slot with a 32-bit dynamic offset.
  if (layer_pitch * (kResidualSlots - 1) > UINT32_MAX)
    return make_error(ErrorCode::Unsupported, "the residual atlas's layer pitch exceeds a dynamic offset");
  auto b = alias_image_memory(ctx, g.residual, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "residual atlas texels");
  if (!b) return b.error();
  if (l[kResidualSlots - 1].offset + window > b->size)
    return make_error(ErrorCode::Unsupported, "the residual atlas's last slot lies outside its memory");
  g.residual_texels = std::move(b.value());
  g.residual_base_bytes = l[0].offset;
  g.residual_layer_bytes = layer_pitch;
  g.residual_window_bytes = window;
  g.residual_row_pitch = uint32_t(l[0].rowPitch / 4);
  g.residual_aliased = true;
  return ok_status();
}
}  // namespace

namespace {
// The baselines store no reflection model and no wavelet blocks: they are
// for wtex-eval's comparisons, not for viewing.
Status check_drawable(const container::ContainerView& c, const std::string& name) {
  if (c.eigen_texture || c.jpeg2000)
    return make_error(ErrorCode::Unsupported, name + ": " + c.metadata.method +
                                                  " is a baseline for wtex-eval; wtex-view renders wavelet-texture, "
                                                  "model-only and image-based containers");
  if (c.mesh.normals.empty()) return make_error(ErrorCode::Unsupported, name + ": the mesh has no normals");
  if (c.mesh.corner_uvs.empty()) return make_error(ErrorCode::Unsupported, name + ": the mesh has no atlas UVs");
  if (c.atlas.face_count() != c.mesh.face_count())
    return make_error(ErrorCode::InvalidData, name + ": atlas and mesh face counts differ");
  return ok_status();
}

// One storage buffer of the container, its errors naming the container.
Status upload_storage(const Context& ctx, Buffer& dst, std::span<const uint8_t> bytes, const std::string& name,
                      const char* what) {
  auto b = upload_buffer(ctx, bytes, kStorage, what);
  if (!b) return make_error(b.error().code(), name + ": " + what + ": " + b.error().detail());
  dst = std::move(b.value());
  return ok_status();
}

// The draw's arrays with every face wound outward (to the side of its
// vertex normals), so the draw can cull back faces exactly where the
// decode skips patches (patch_culling.h). Corners 1 and 2 swap together
// with their atlas UVs, which leaves the interpolated attributes of every
// fragment unchanged.
MeshArrays outward_mesh(const container::ContainerView& c) {
  const container::MeshData& mesh = c.mesh;
  MeshArrays m{mesh.positions, mesh.normals, mesh.corner_uvs, mesh.indices, {}, {}};
  const PatchCulling culling(c);
  for (uint32_t f = 0; f < mesh.face_count(); ++f) {
    if (!culling.flipped(f)) continue;
    std::swap(m.indices[3 * f + 1], m.indices[3 * f + 2]);
    std::swap(m.corner_uvs[6 * f + 2], m.corner_uvs[6 * f + 4]);
    std::swap(m.corner_uvs[6 * f + 3], m.corner_uvs[6 * f + 5]);
  }
  for (const container::PatchOrigin& o : c.atlas.origins) {
    m.origins.push_back(o.x);
    m.origins.push_back(o.y);
  }
  if (c.atlas.mixed_sizes())
    for (uint32_t f = 0; f < c.atlas.face_count(); ++f) m.sides.push_back(c.atlas.side(f));
  return m;
}

// Each mesh.vert array of one chunk (or of the whole mesh) in its buffer.
Status upload_draw_arrays(const Context& ctx, const MeshArrays& m, const std::string& name, Buffer& positions,
                          Buffer& normals, Buffer& indices, Buffer& corner_uvs, Buffer& sides) {
  WTEX_TRY(upload_storage(ctx, positions, as_bytes(m.positions), name, "positions"));
  WTEX_TRY(upload_storage(ctx, normals, as_bytes(m.normals), name, "normals"));
  WTEX_TRY(upload_storage(ctx, indices, as_bytes(m.indices), name, "indices"));
  WTEX_TRY(upload_storage(ctx, corner_uvs, as_bytes(m.corner_uvs), name, "corner UVs"));
  if (m.sides.empty()) return ok_status();
  return upload_storage(ctx, sides, as_bytes(m.sides), name, "patch sides");
}

// Above one binding, the draw's arrays in chunks; the whole-mesh buffers
// are placeholders, but for the origins the decode reads.
Status upload_mesh_chunks(const Context& ctx, const MeshArrays& m, const std::string& name, uint64_t limit,
                          GpuContainer& g) {
  for (const MeshChunk& c : split_mesh(m, limit)) {
    GpuMeshChunk& gc = g.mesh_chunks.emplace_back();
    gc.first_face = c.first_face;
    gc.face_count = c.face_count;
    WTEX_TRY(upload_draw_arrays(ctx, c.arrays, name, gc.positions, gc.normals, gc.indices, gc.corner_uvs, gc.sides));
    WTEX_TRY(upload_storage(ctx, gc.origins, as_bytes(c.arrays.origins), name, "patch origins (mesh chunk)"));
  }
  return upload_draw_arrays(ctx, MeshArrays{}, name, g.positions, g.normals, g.indices, g.corner_uvs, g.sides);
}

Status upload_mesh(const Context& ctx, const container::ContainerView& c, const std::string& name, uint64_t limit,
                   GpuContainer& g) {
  const container::MeshData& mesh = c.mesh;
  g.face_count = mesh.face_count();
  g.mixed_patch_sides = c.atlas.mixed_sizes();
  // The reader checks that positions are finite.
  if (mesh.positions.size() >= 3) g.bounds_lo = g.bounds_hi = {mesh.positions[0], mesh.positions[1], mesh.positions[2]};
  for (size_t i = 0; i + 2 < mesh.positions.size(); i += 3)
    for (int k = 0; k < 3; ++k) {
      g.bounds_lo[k] = std::min(g.bounds_lo[k], mesh.positions[i + k]);
      g.bounds_hi[k] = std::max(g.bounds_hi[k], mesh.positions[i + k]);
    }
  const MeshArrays m = outward_mesh(c);
  WTEX_TRY(upload_storage(ctx, g.origins, as_bytes(m.origins), name, "patch origins"));
  if (!mesh_fits_one_binding(m, limit)) return upload_mesh_chunks(ctx, m, name, limit, g);
  return upload_draw_arrays(ctx, m, name, g.positions, g.normals, g.indices, g.corner_uvs, g.sides);
}

Status upload_albedo(const Context& ctx, const container::ContainerView& c, const std::string& name, GpuContainer& g) {
  const uint32_t W = c.atlas.width, H = c.atlas.height;
  std::vector<float> rgba(size_t(W) * H * 4, 0.0f);
  if (c.diffuse) {
    auto a = decode::decode_albedo(*c.diffuse);
    if (!a) return make_error(a.error().code(), name + ": " + a.error().detail());
    if (a->width != W || a->height != H) return make_error(ErrorCode::InvalidData, name + ": albedo and atlas sizes differ");
    for (size_t i = 0; i < size_t(W) * H; ++i)
      for (int k = 0; k < 3; ++k) rgba[4 * i + k] = a->rgb[3 * i + k];
  }
  const ImageSpec spec{W, H, 1, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT};
  auto albedo = create_image(ctx, spec, "albedo atlas");
  if (!albedo) return albedo.error();
  g.albedo = std::move(albedo.value());
  return upload_image(ctx, g.albedo, as_bytes(rgba));
}

// The raw block table and entries, where the decode reads them and they
// fit one binding each (`limit` bytes); placeholders otherwise.
Status upload_coefficients(const Context& ctx, const container::CoefficientsView& cv, const std::string& name,
                           const UploadOptions& options, uint64_t limit, GpuContainer& g) {
  if (cv.channels() > 3)
    return make_error(ErrorCode::Unsupported, name + ": residual with " + std::to_string(cv.channels()) + " channels");
  // The shader indexes entries with 32-bit uints (two per entry).
  if (cv.entry_count() >= (1ull << 31))
    return make_error(ErrorCode::LimitExceeded, name + ": more than 2^31 coefficient entries");
  g.block_count = static_cast<uint32_t>(cv.block_count());
  g.has_residual = g.block_count > 0;
  g.raw_coefficients = options.raw_coefficients;
  g.block_table_bound = g.raw_coefficients && cv.block_table_bytes().size() <= limit;
  WTEX_TRY(upload_storage(ctx, g.blocks, g.block_table_bound ? cv.block_table_bytes() : std::span<const uint8_t>{},
                          name, "coefficient block table"));
  g.raw_entries_bound = g.raw_coefficients && cv.entry_bytes().size() <= limit;
  return upload_storage(ctx, g.entries, g.raw_entries_bound ? cv.entry_bytes() : std::span<const uint8_t>{}, name,
                        "coefficient entries");
}

// The residual atlas in the layout the device suits (GpuContainer::residual),
// cleared to zero and left in GENERAL layout.
Status create_residual_atlas(const Context& ctx, const container::ContainerView& c, const std::string& name,
                             const UploadOptions& options, uint64_t atlas_limit, GpuContainer& g) {
  const uint32_t W = c.atlas.width, H = c.atlas.height;
  const bool linear = options.alias_residual && can_alias_residual(ctx, W, H, atlas_limit);
  const ImageSpec spec{W, H, linear ? kResidualSlots : 3 * kResidualSlots, linear ? kPackedFormat : kTiledFormat,
                       kResidualUsage, VK_IMAGE_ASPECT_COLOR_BIT,
                       linear ? VK_IMAGE_TILING_LINEAR : VK_IMAGE_TILING_OPTIMAL};
  auto residual = create_image(ctx, spec, linear ? "residual atlas (packed)" : "residual atlas (tiled)");
  if (!residual) return residual.error();
  g.residual = std::move(residual.value());
  if (linear) {
    // The device said it supports this image; an aliasing failure is then
    // a real error, not a reason to decode differently.
    auto st = alias_residual_texels(ctx, g, atlas_limit);
    if (!st) return make_error(st.error().code(), name + ": " + st.error().detail());
  }
  return ctx.submit_and_wait([&](VkCommandBuffer cb) {
    image_barrier(cb, g.residual.image, g.residual.layers, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, 0,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkClearColorValue zero{};
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, g.residual.layers};
    vkCmdClearColorImage(cb, g.residual.image, VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &range);
    image_barrier(cb, g.residual.image, g.residual.layers, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT);
  });
}

Status create_samplers(const Context& ctx, GpuContainer& g) {
  auto s = make_sampler(ctx, VK_FILTER_NEAREST, "nearest sampler");
  if (!s) return s.error();
  g.nearest = std::move(s.value());
  auto l = make_sampler(ctx, VK_FILTER_LINEAR, "bilinear patch sampler");
  if (!l) return l.error();
  g.linear = std::move(l.value());
  g.linear_filter = filters_linearly(ctx, VK_FORMAT_R32G32B32A32_SFLOAT) && filters_linearly(ctx, g.residual.format);
  return ok_status();
}
}  // namespace

Result<GpuContainer> upload_container(const Context& ctx, const container::ContainerView& c, const std::string& name,
                                      const UploadOptions& options) {
  // Test limits below the device's, where given.
  const auto binding_limit = [&](uint64_t bytes) {
    return bytes > 0 ? std::min(bytes, ctx.max_binding_bytes()) : ctx.max_binding_bytes();
  };
  WTEX_TRY(check_drawable(c, name));
  GpuContainer g;
  WTEX_TRY(upload_mesh(ctx, c, name, binding_limit(options.mesh_binding_bytes), g));
  WTEX_TRY(upload_albedo(ctx, c, name, g));
  if (c.specular) g.lobe = decode::decode_lobe(*c.specular);
  if (c.coefficients)
    WTEX_TRY(upload_coefficients(ctx, *c.coefficients, name, options, binding_limit(options.coefficient_binding_bytes), g));
  WTEX_TRY(create_residual_atlas(ctx, c, name, options, binding_limit(options.atlas_binding_bytes), g));
  WTEX_TRY(create_samplers(ctx, g));
  return g;
}

}  // namespace wtex::runtime
