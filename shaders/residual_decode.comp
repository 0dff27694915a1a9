#version 450
#extension GL_GOOGLE_include_directive : require
// Residual decode for one view, per (face, channel) block.
// The block's leading entries (its --budget prefix) are contracted with the
// per-view synthesis table: row r = (x*y_length + y)*sample_count + s of the
// table holds the patch (m*m texels) that a unit coefficient at (x, y, s)
// contributes to the current view, already blended over the interpolation
// weights of the sampling axes. O(entries * m*m) per block, no atomics, no
// shared memory.
#include "runtime_layout.h"
#include "decode_layout.h"

// One workgroup per (face, channel) block; its 64 invocations stride over
// the m*m patch texels (m = 8: one each, m = 16: four). Every invocation
// walks the same entry list (uniform loads) and reads an entry's table row
// at consecutive addresses across the group, which vectorizes on llvmpipe's
// SIMD lanes and coalesces on a GPU. No private arrays, no shared memory, no
// atomics. (One invocation per block with an m*m private accumulator would
// gather from unrelated table rows in every lane and spill the array to
// scratch memory: llvmpipe ran that layout several times slower.)
layout(local_size_x = 64) in;
layout(constant_id = 0) const uint PATCH = 8u;  // m, the atlas patch size
// Entry values are int32 times the block scale (QuantizedInt32, and Compact
// as the reader expands it) rather than float32 bits; fixed per container.
layout(constant_id = 1) const bool QUANTIZED = true;

layout(push_constant) uniform Push { DecodePush pc; };
// BlockRecord of common/container/format.h as 8 uints: face, channel,
// first_entry (lo, hi), entry_count, scale bits, reserved x2.
layout(std430, set = 0, binding = WTEX_DECODE_BLOCKS) readonly buffer Blocks { uint blocks[]; };
// EntryRecord: (packed index, value bits).
layout(std430, set = 0, binding = WTEX_DECODE_ENTRIES) readonly buffer Entries { uvec2 entries[]; };
// Entries each block uses under the current budget (CPU computes it once per budget).
layout(std430, set = 0, binding = WTEX_DECODE_LIMITS) readonly buffer Limits { uint limits[]; };
layout(std430, set = 0, binding = WTEX_DECODE_ROW) readonly buffer Table { float table[]; };
// Patch origin (x, y) per face.
layout(std430, set = 0, binding = WTEX_DECODE_ORIGINS) readonly buffer Origins { uint origins[]; };
// The tiled atlas (not ATLAS_BUFFER): one layer per residual channel,
// blocks of one face write different channels.
layout(set = 0, binding = WTEX_DECODE_ATLAS_IMAGE, r32f) uniform writeonly image2DArray residual;
// The packed LINEAR RGBA32F atlas whose slot 0 WTEX_MALLAT_ATLAS_TEXELS aliases (CPU
// devices, GpuContainer::residual_aliased): each block writes its own
// channel with buffer stores (an imageStore writes all four channels).
layout(constant_id = 2) const bool ATLAS_BUFFER = false;
layout(std430, set = 0, binding = WTEX_MALLAT_ATLAS_TEXELS) writeonly buffer AtlasTexels { float atlas_texels[]; };

const uint MM = PATCH * PATCH;

void main() {
  uint b = gl_WorkGroupID.x;
  if (b >= pc.block_count) return;
  uint face = blocks[b * 8u + 0u];
  uint channel = blocks[b * 8u + 1u];
  uint first = blocks[b * 8u + 2u];  // the CPU refused containers with entries past 2^31
  float scale = uintBitsToFloat(blocks[b * 8u + 5u]);
  uint n = limits[b];
  uint x_mask = (1u << pc.x_bits) - 1u;
  uint y_mask = (1u << pc.y_bits) - 1u;
  ivec2 origin = ivec2(origins[2u * face], origins[2u * face + 1u]);

  for (uint o = gl_LocalInvocationID.x; o < MM; o += gl_WorkGroupSize.x) {  // texel x*m + y
    float acc = 0.0;
    for (uint k = 0u; k < n; ++k) {
      uvec2 entry = entries[first + k];
      float v = (QUANTIZED ? float(int(entry.y)) : uintBitsToFloat(entry.y)) * scale;
      uint x = entry.x & x_mask;
      uint y = (entry.x >> pc.x_bits) & y_mask;
      uint s = entry.x >> (pc.x_bits + pc.y_bits);
      acc += v * table[((x * pc.y_length + y) * pc.sample_count + s) * MM + o];
    }
    ivec2 texel = origin + ivec2(o / PATCH, o % PATCH);
    if (ATLAS_BUFFER)  // slot 0
      atlas_texels[uint(texel.y) * pc.row_pitch + 4u * uint(texel.x) + channel] = acc;
    else
      imageStore(residual, ivec3(texel, int(channel)), vec4(acc));
  }
}
