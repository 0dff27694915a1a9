#version 450
#extension GL_GOOGLE_include_directive : require
// Residual decode of one view for blocks stored with the separable
// decomposition (docs/wavelet.md): 2-D Mallat over the patch ⊗ Mallat over
// the sampling axes. Per (face, channel) block:
//   1. contract the sampling axes: every entry (x, y, s, v) of the budget
//      prefix adds v · row[s] to the m×m wavelet-domain patch at (x, y),
//      where row = the view's synthesis row of the sampling axes, already
//      blended over the interpolation weights (runtime/sample_synthesis.h);
//      O(entries), no atomics: one invocation owns one block;
//   2. the 2-D inverse DWT of that patch (periodized, per-axis levels);
//   3. scale by the block scale and write the patch into the residual atlas.
#include "runtime_layout.h"
#include "decode_layout.h"

// One invocation per block, WTEX_PATCH_DECODE_GROUP_SIZE per workgroup: few workgroups (llvmpipe pays
// per workgroup), and the whole patch stays private to one invocation.
layout(local_size_x = WTEX_PATCH_DECODE_GROUP_SIZE) in;
layout(constant_id = 0) const uint PATCH = 16u;    // m
layout(constant_id = 1) const uint LEVELS_X = 3u;  // levels of axis 0 (x)
layout(constant_id = 2) const uint LEVELS_Y = 3u;  // levels of axis 1 (y)
layout(constant_id = 3) const uint TAPS = 4u;      // filter length F (db1 2, db2 4, db4 8)
// Entry values are int32 times the block scale (QuantizedInt32, and Compact
// as the reader expands it) rather than float32 bits; fixed per container.
layout(constant_id = 4) const bool QUANTIZED = true;
// Entries regrouped by the CPU once per budget (SeparableDecoder::set_budget):
// each block's budget prefix sorted by sample index, as (packed index, float
// value bits), with per-block offsets per sample. A view then visits only
// the samples its row does not zero (about a third of them for one
// turntable axis) and reads each weight once for all lanes. Off when the
// offset table would not fit one binding; then every entry is visited.
layout(constant_id = 5) const bool GROUPED = true;
// --precision fp16 (GROUPED only): each grouped entry is one uint, the
// patch position x | y << x_bits in the high 16 bits and the coefficient
// itself (block scale applied, clamped to the finite half range by the CPU)
// as IEEE binary16 in the low 16 bits; half the bytes of (index, float).
layout(constant_id = 6) const bool FP16 = false;
// The residual atlas is the packed LINEAR RGBA32F image whose memory
// WTEX_SEPARABLE_ATLAS_TEXELS aliases (CPU devices, GpuContainer::residual_aliased): texels
// are written with buffer stores, which llvmpipe runs far faster than
// imageStore, and each block writes its own channel of them (an imageStore
// writes all four and would overwrite the face's other channels).
layout(constant_id = 7) const bool ATLAS_BUFFER = false;

layout(push_constant) uniform Push { PatchDecodePush pc; };
// BlockRecord of common/container/format.h as 8 uints: face, channel,
// first_entry (lo, hi), entry_count, scale bits, reserved x2. GROUPED: the
// records of the bound chunk's blocks only, the first being block_base.
layout(std430, set = 0, binding = WTEX_DECODE_BLOCKS) readonly buffer Blocks { uint blocks[]; };
// EntryRecord: (packed index, value bits).
layout(std430, set = 0, binding = WTEX_DECODE_ENTRIES) readonly buffer Entries { uvec2 entries[]; };
// Entries each block uses under the current budget (CPU computes it once per budget).
layout(std430, set = 0, binding = WTEX_DECODE_LIMITS) readonly buffer Limits { uint limits[]; };
// The view's synthesis row over the padded flat sample index; GROUPED: its
// nonzero (sample, weight bits) pairs, pc.active_count of them.
layout(std430, set = 0, binding = WTEX_DECODE_ROW) readonly buffer Row { uint row_bits[]; };
// Patch origin (x, y) per face.
layout(std430, set = 0, binding = WTEX_DECODE_ORIGINS) readonly buffer Origins { uint origins[]; };
// The tiled atlas (not ATLAS_BUFFER): one layer per residual channel and
// atlas slot (layer 3 × slot + channel), blocks of one face write different
// channels.
layout(set = 0, binding = WTEX_DECODE_ATLAS_IMAGE, r32f) uniform writeonly image2DArray residual;
// The blocks to decode this view (all of them, or those not culled).
layout(std430, set = 0, binding = WTEX_SEPARABLE_DECODE_LIST) readonly buffer DecodeList { uint decode_list[]; };
// GROUPED: block b's entries of sample s are grouped_entries[o[s] .. o[s+1])
// with o = sample_offset[(b - block_base) * (S + 1) ...]: these three bindings hold
// one chunk of blocks (runtime/entry_chunks.h), offsets relative to it.
layout(std430, set = 0, binding = WTEX_SEPARABLE_SAMPLE_OFFSETS) readonly buffer SampleOffsets { uint sample_offset[]; };
layout(std430, set = 0, binding = WTEX_SEPARABLE_GROUPED_ENTRIES) readonly buffer GroupedEntries { uvec2 grouped_entries[]; };
// FP16: the same grouping, one packed uint per entry.
layout(std430, set = 0, binding = WTEX_SEPARABLE_GROUPED_HALF) readonly buffer GroupedHalfEntries { uint grouped_half[]; };
// ATLAS_BUFFER: the texels of the atlas slot written (a dynamic window of
// the aliasing buffer; PatchDecodePush addressing).
layout(std430, set = 0, binding = WTEX_SEPARABLE_ATLAS_TEXELS) writeonly buffer AtlasTexels { float atlas_texels[]; };

const uint MM = PATCH * PATCH;
const bool POW2 = (PATCH & (PATCH - 1u)) == 0u;

float tap(vec4 taps[2], uint k) { return taps[k >> 2u][k & 3u]; }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.block_count) return;
  uint b = decode_list[pc.list_base + i];
  // GROUPED binds the chunk's own block records, from its first block.
  uint r = GROUPED ? b - pc.block_base : b;
  uint face = blocks[r * 8u + 0u];
  uint channel = blocks[r * 8u + 1u];
  uint first = blocks[r * 8u + 2u];  // the CPU refused containers with entries past 2^31
  // FP16 entries hold the coefficient with the block scale already applied.
  float scale = FP16 ? 1.0 : uintBitsToFloat(blocks[r * 8u + 5u]);
  uint n = limits[b];
  uint x_mask = (1u << pc.x_bits) - 1u;
  uint y_mask = (1u << pc.y_bits) - 1u;
  uint s_shift = pc.x_bits + pc.y_bits;

  // 1. Sampling-axis contraction into the wavelet-domain patch cs[x*m + y].
  float cs[MM];
  for (uint t = 0u; t < MM; ++t) cs[t] = 0.0;
  if (GROUPED) {
    uint base = (b - pc.block_base) * (pc.sample_count + 1u);  // this chunk's offsets (b >= block_base)
    for (uint a = 0u; a < pc.active_count; ++a) {
      uint si = row_bits[2u * a];  // the same for every invocation
      float w = uintBitsToFloat(row_bits[2u * a + 1u]);
      uint k1 = sample_offset[base + si + 1u];
      if (FP16) {
        for (uint k = sample_offset[base + si]; k < k1; ++k) {
          uint e = grouped_half[k];
          uint pos = fp16_entry_position(e);
          cs[(pos & x_mask) * PATCH + ((pos >> pc.x_bits) & y_mask)] += unpackHalf2x16(e).x * w;
        }
      } else {
        for (uint k = sample_offset[base + si]; k < k1; ++k) {
          uvec2 e = grouped_entries[k];
          cs[(e.x & x_mask) * PATCH + ((e.x >> pc.x_bits) & y_mask)] += uintBitsToFloat(e.y) * w;
        }
      }
    }
  } else {
    for (uint k = 0u; k < n; ++k) {
      uvec2 e = entries[first + k];
      float w = uintBitsToFloat(row_bits[e.x >> s_shift]);
      if (w == 0.0) continue;  // most synthesis rows are sparse: no work for this entry
      float v = QUANTIZED ? float(int(e.y)) : uintBitsToFloat(e.y);
      cs[(e.x & x_mask) * PATCH + ((e.x >> pc.x_bits) & y_mask)] += v * w;
    }
  }

  // BEGIN generic patch: steps 2 and 3 with loops. Build-time variants for
  // common (m, levels, taps) replace this region with straight-line code
  // (shaders/gen/unroll_patch_decode.py), where every index is a constant.
  float c[MM];
  for (uint t = 0u; t < MM; ++t) c[t] = cs[t];

  // 2. 2-D inverse, coarsest level first. At level j the transformed corner
  // has length m / 2^min(j-1, L_a) on axis a, and axis a is synthesised
  // there when j <= L_a. One periodized synthesis step of a line of even
  // length len (h = len/2 lows a, then h highs d) is the transpose of the
  // analysis a[q] = sum_k dec_lo[k] x[(2q + F/2 - k) mod len]:
  //   x[(2q + F/2 - k) mod len] += dec_lo[k] a[q] + dec_hi[k] d[q].
  float line[PATCH];
  const uint L = max(LEVELS_X, LEVELS_Y);
  for (uint j = L; j >= 1u; --j) {
    uint nx = PATCH >> min(j - 1u, LEVELS_X);
    uint ny = PATCH >> min(j - 1u, LEVELS_Y);
    for (uint axis = 0u; axis < 2u; ++axis) {
      if (j > (axis == 0u ? LEVELS_X : LEVELS_Y)) continue;
      uint len = axis == 0u ? nx : ny;      // along the axis
      uint lines = axis == 0u ? ny : nx;    // across it
      uint stride = axis == 0u ? PATCH : 1u;
      uint step = axis == 0u ? 1u : PATCH;  // between lines
      uint h = len / 2u;
      for (uint l = 0u; l < lines; ++l) {
        uint base = l * step;
        for (uint t = 0u; t < len; ++t) line[t] = 0.0;
        for (uint q = 0u; q < h; ++q) {
          float a = c[base + q * stride];
          float d = c[base + (q + h) * stride];
          for (uint k = 0u; k < TAPS; ++k) {
            // + TAPS * len keeps the dividend positive (k < TAPS, len >= 2);
            // len is m / 2^j, a power of two whenever m is (then a mask).
            uint u = 2u * q + TAPS / 2u + TAPS * len - k;
            uint t = POW2 ? (u & (len - 1u)) : (u % len);
            line[t] += tap(pc.dec_lo, k) * a + tap(pc.dec_hi, k) * d;
          }
        }
        for (uint t = 0u; t < len; ++t) c[base + t * stride] = line[t];
      }
    }
  }

  // 3. Write the patch (x = image column, y = image row).
  ivec2 origin = ivec2(origins[2u * face], origins[2u * face + 1u]);
  if (ATLAS_BUFFER) {
    uint at = uint(origin.y) * pc.row_pitch + 4u * uint(origin.x) + channel;
    for (uint t = 0u; t < MM; ++t) atlas_texels[at + (t % PATCH) * pc.row_pitch + 4u * (t / PATCH)] = c[t] * scale;
  } else {
    for (uint t = 0u; t < MM; ++t)
      imageStore(residual, ivec3(origin + ivec2(t / PATCH, t % PATCH), int(channel + pc.layer_base)), vec4(c[t] * scale));
  }
  // END generic patch
}
