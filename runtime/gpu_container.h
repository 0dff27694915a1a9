// A container's data on the GPU: mesh arrays, patch origins, the albedo
// atlas, the coefficient blocks and entries (uploaded as the reader's raw
// bytes), and the images the decode writes and the draw reads.
#pragma once

#include <array>
#include <optional>

#include "common/container/container_reader.h"
#include "common/decode/decoded_parameters.h"
#include "runtime/atlas_slots.h"  // kResidualSlots: each slot holds a decoded residual the draw sums
#include "runtime/vk_resources.h"

namespace wtex::runtime {

// The draw's mesh arrays of faces first_face .. first_face + face_count - 1
// with their own vertices (runtime/mesh_chunks.h), each within one binding.
struct GpuMeshChunk {
  uint32_t first_face = 0, face_count = 0;
  Buffer positions, normals, indices, corner_uvs, origins, sides;  // sides: mixed atlases only
};

struct GpuContainer {
  Buffer positions, normals, indices, corner_uvs, origins;
  // Each face's patch side (one uint per face) where the sides are mixed;
  // empty otherwise (the draw then uses the atlas's one side).
  Buffer sides;
  // Empty when every mesh array fits one storage binding: the draw reads
  // the buffers above. Otherwise the draw reads these chunks, one
  // descriptor set and draw call each, and positions, normals, indices,
  // corner_uvs and sides are 16-byte placeholders; `origins` stays whole
  // for the decode (8 bytes a face: refused above about 16.7 million faces).
  std::vector<GpuMeshChunk> mesh_chunks;
  Buffer blocks, entries;  // raw BlockRecord / EntryRecord bytes
  // The raw entries fit one storage binding and are in `entries`. Above
  // it `entries` is a 16-byte placeholder: the grouped separable decode
  // splits its own copy of them (runtime/entry_chunks.h), and the paths
  // that read raw entries refuse the container.
  bool raw_entries_bound = true;
  // The same for the block table (32 bytes per block: about 4.2 million
  // blocks fill 128 MiB): above one binding `blocks` is a placeholder, the
  // grouped separable decode binds its own copy of each chunk's records,
  // and the other paths refuse the container.
  bool block_table_bound = true;
  // Faces of different patch sides (docs/container.md §2.3.1): the
  // separable decode runs a pass per side, and the draw (mesh.vert
  // MIXED_SIDES) clamps each face's lookups to its own side from `sides`.
  bool mixed_patch_sides = false;
  // Whether the raw entries and block table were uploaded at all
  // (UploadOptions::raw_coefficients); when not, both are placeholders.
  bool raw_coefficients = true;
  Image albedo;            // RGBA32F atlas (zero without a diffuse section)
  // The residual atlas, GENERAL layout after create, in one of two layouts:
  //  - tiled (GPUs): R32F, layer 3 slot + channel, written with imageStore;
  //  - packed (CPU devices, lavapipe): RGBA32F with LINEAR tiling, layer =
  //    slot, channels in RGB (A unused). `residual_texels` aliases its
  //    memory, so the decode writes texels with buffer stores, which
  //    llvmpipe runs far faster than imageStore, and the draw fetches a
  //    slot once instead of once per channel (docs/performance.md).
  //    Slot k's texels are the window of residual_window_bytes at byte
  //    residual_base_bytes + k residual_layer_bytes of `residual_texels`;
  //    channel c of texel (x, y) is float y residual_row_pitch + 4 x + c of
  //    it. The decode binds one window at a time, so only a slot, not the
  //    whole atlas, has to fit one storage binding.
  Image residual;
  bool residual_aliased = false;  // the packed layout
  Buffer residual_texels;
  uint64_t residual_base_bytes = 0, residual_layer_bytes = 0, residual_window_bytes = 0;
  uint32_t residual_row_pitch = 0;  // floats
  // Image layers per slot: 3 tiled (a channel each), 1 packed.
  uint32_t residual_layers_per_slot() const { return residual_aliased ? 1u : 3u; }
  VkOwner<VkSampler> nearest;
  // Bilinear, clamp to edge, no mipmaps: the draw's patch lookup (shade.frag).
  VkOwner<VkSampler> linear;
  // The device filters RGBA32F and R32F linearly (lavapipe does); otherwise
  // the draw computes the bilinear weights itself from four texelFetch.
  bool linear_filter = false;
  uint32_t face_count = 0, block_count = 0;
  // Object-space bounding box of the mesh: the draw's screen rectangle
  // (runtime/screen_rect.h).
  std::array<float, 3> bounds_lo{}, bounds_hi{};
  bool has_residual = false;
  decode::Lobe lobe;
};

struct UploadOptions {
  // Give the residual atlas the packed layout (LINEAR tiling, RGBA32F, a
  // buffer over its texels) where the device is a CPU (lavapipe) that
  // samples, filters and stores such images; elsewhere (a GPU samples
  // tiled images faster) and when off, the atlas is an ordinary tiled R32F
  // image written with imageStore.
  bool alias_residual = true;
  // The most bytes of raw entries or of the block table one binding may
  // hold (0: the device's maxStorageBufferRange; smaller in tests), above
  // which they are not uploaded (raw_entries_bound, block_table_bound false).
  uint64_t coefficient_binding_bytes = 0;
  // The same for each mesh array the draw reads, above which the mesh is
  // cut into chunks (GpuContainer::mesh_chunks).
  uint64_t mesh_binding_bytes = 0;
  // The same for one slot of the packed residual atlas, above which the
  // atlas is the tiled one.
  uint64_t atlas_binding_bytes = 0;
  // Upload the raw entries and the block table, which the Mallat and the
  // ungrouped separable decodes read. The grouped separable decode uploads
  // its own regrouped copies and per-chunk block records
  // (runtime/entry_chunks.h) and never reads these: the viewer turns this
  // off for it, which saves 8 bytes per entry and 32 per block of device
  // memory and upload (fish at 20:1: 9.1 MB and 0.4 MB).
  bool raw_coefficients = true;
};

// Unsupported / InvalidData / LimitExceeded with the container's name when
// something cannot be drawn (no normals, more than 3 residual channels,
// patch origins above one storage binding, entries past 2^31).
Result<GpuContainer> upload_container(const Context& ctx, const container::ContainerView& c, const std::string& name,
                                      const UploadOptions& options = {});

}  // namespace wtex::runtime
