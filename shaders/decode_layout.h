// The interface of the two residual decode shaders that the C++ side must
// match, written once here and included by both (GLSL through
// GL_GOOGLE_include_directive), as runtime_layout.h does for the structs:
// descriptor binding numbers (set 0), the separable decode's workgroup size
// (the C++ dispatch count divides by it) and the packing of fp16 entries
// (the CPU packs them, the shader unpacks).
#ifndef WTEX_DECODE_LAYOUT_H
#define WTEX_DECODE_LAYOUT_H

#ifdef __cplusplus
#include <cstdint>
namespace wtex::runtime::gpu {
using uint = uint32_t;
#define WTEX_SHARED_FUNCTION inline constexpr
#else
#define WTEX_SHARED_FUNCTION
#endif

// Bindings both decodes read.
#define WTEX_DECODE_BLOCKS 0   // BlockRecord of common/container/format.h as 8 uints
#define WTEX_DECODE_ENTRIES 1  // raw EntryRecord: (packed index, value bits)
#define WTEX_DECODE_LIMITS 2   // entries each block uses under the current budget
#define WTEX_DECODE_ROW 3      // separable: the view's synthesis row; Mallat: its synthesis table
#define WTEX_DECODE_ORIGINS 4  // patch origin (x, y) per face
#define WTEX_DECODE_ATLAS_IMAGE 5  // the tiled residual atlas (imageStore)

// The Mallat decode (shaders/residual_decode.comp).
#define WTEX_MALLAT_ATLAS_TEXELS 6  // the packed atlas's slot 0 (buffer stores)
#define WTEX_MALLAT_BINDING_COUNT 7

// The separable decode (shaders/patch_decode.comp).
#define WTEX_SEPARABLE_DECODE_LIST 6      // the blocks to decode this view
#define WTEX_SEPARABLE_SAMPLE_OFFSETS 7   // grouped: per block and sample, where its entries start
#define WTEX_SEPARABLE_GROUPED_ENTRIES 8  // grouped fp32: (packed index, value bits)
#define WTEX_SEPARABLE_GROUPED_HALF 9     // grouped fp16: one packed uint per entry (below)
#define WTEX_SEPARABLE_ATLAS_TEXELS 10    // the packed atlas, one slot's window (a dynamic offset)
#define WTEX_SEPARABLE_BINDING_COUNT 11

// One invocation per block, this many per workgroup.
#define WTEX_PATCH_DECODE_GROUP_SIZE 32

// An fp16 grouped entry: the patch position x | y << x_bits in the high 16
// bits, the coefficient as IEEE binary16 in the low 16 (unpackHalf2x16 reads
// them in GLSL).
#define WTEX_FP16_POSITION_SHIFT 16u
WTEX_SHARED_FUNCTION uint pack_fp16_entry(uint position, uint half_bits) {
  return (position << WTEX_FP16_POSITION_SHIFT) | half_bits;
}
WTEX_SHARED_FUNCTION uint fp16_entry_position(uint entry) { return entry >> WTEX_FP16_POSITION_SHIFT; }

#undef WTEX_SHARED_FUNCTION
#ifdef __cplusplus
}  // namespace wtex::runtime::gpu
#endif

#endif
