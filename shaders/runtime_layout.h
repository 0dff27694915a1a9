// Buffer layouts shared by the C++ runtime and the GLSL shaders: written once
// here, included by both (GLSL through GL_GOOGLE_include_directive). Only
// scalars, vec4 and mat4: a vec3 in a buffer pads differently in std140,
// std430 and C++. The C++ side static_asserts sizes and offsets.
#ifndef WTEX_RUNTIME_LAYOUT_H
#define WTEX_RUNTIME_LAYOUT_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
namespace wtex::runtime::gpu {
using uint = uint32_t;
struct vec4 { float x, y, z, w; };
struct mat4 { float m[16]; };  // column-major, as GLSL reads it
#endif

#define WTEX_MAX_LIGHTS 8

// Output modes of the fragment shader (--mode).
#define WTEX_MODE_FULL 0u
#define WTEX_MODE_MODEL 1u
#define WTEX_MODE_RESIDUAL 2u
#define WTEX_MODE_DIFFUSE 3u
#define WTEX_MODE_SPECULAR 4u

// Specular lobe selector (specialization constant of the fragment shader).
#define WTEX_LOBE_NONE 0u
#define WTEX_LOBE_SIMPLE 1u  // eq. 13
#define WTEX_LOBE_FULL 2u    // eq. 9

// Per-frame uniforms of the draw (std140).
struct FrameUniforms {
  mat4 view_proj;                        // object -> clip
  vec4 camera_position;                  // object space, w unused
  vec4 light_position[WTEX_MAX_LIGHTS];  // object space, w unused
  vec4 light_intensity[WTEX_MAX_LIGHTS]; // per channel, w unused
  vec4 ks;                               // K_s per channel, w unused
  uint light_count;
  uint mode;
  float sigma;
  float eta;
  uint atlas_width;
  uint atlas_height;
  uint patch_size;
  uint reserved0;
  // The residual is the sum over the atlas slots of weight × slot (layer k
  // of the packed atlas, layers 3k .. 3k + 2 of the tiled one hold slot k;
  // runtime/gpu_container.h): one slot with weight 1 for a blended decode,
  // or one grid sample per slot blended here per fragment (runtime/viewer.h).
  vec4 residual_weights;
};

// Push constants of the residual decode (std430 push-constant block).
struct DecodePush {
  uint block_count;
  uint x_bits;
  uint y_bits;
  uint y_length;       // padded y length: coefficient (x, y, s) is row (x*y_length + y)*sample_count + s
  uint sample_count;   // padded product of the sampling-axis lengths
  uint quantized;      // 1: int32 entry values (informational; the shader uses its QUANTIZED specialization constant)
  // ATLAS_BUFFER: slot 0 of the packed atlas, addressed as in PatchDecodePush.
  uint row_pitch;
  uint reserved0;
};

// Push constants of the separable patch decode (shaders/patch_decode.comp).
struct PatchDecodePush {
  uint block_count;   // blocks in the decode list
  uint x_bits;
  uint y_bits;
  uint active_count;  // grouped entries: (sample, weight) pairs of the view's row that are not 0
  vec4 dec_lo[2];     // analysis low-pass taps 0..7 (the inverse scatters with them; unused taps 0)
  vec4 dec_hi[2];     // analysis high-pass taps
  uint sample_count;  // grouped entries: S, the padded flat sample count (offsets per block: S + 1)
  // Grouped entries split across bindings (runtime/entry_chunks.h): one
  // dispatch per chunk decodes decode_list[list_base ..] (block_count of
  // them), whose offsets start at block block_base of the chunk's table.
  uint list_base;
  uint block_base;
  uint layer_base;  // tiled atlas: first residual layer written, 3 × the atlas slot (FrameUniforms.residual_weights)
  // ATLAS_BUFFER (the packed atlas, GpuContainer::residual_aliased): channel
  // c of texel (x, y) is atlas_texels[y row_pitch + 4 x + c] (floats) of
  // the bound slot's window.
  uint row_pitch;
  uint reserved2;
  uint reserved3;
  uint reserved4;
};

#ifdef __cplusplus
static_assert(sizeof(PatchDecodePush) == 112);
static_assert(offsetof(PatchDecodePush, dec_lo) == 16);
static_assert(offsetof(PatchDecodePush, dec_hi) == 48);
static_assert(sizeof(FrameUniforms) == 64 + 16 + 16 * WTEX_MAX_LIGHTS * 2 + 16 + 32 + 16);
static_assert(offsetof(FrameUniforms, residual_weights) == 96 + 32 * WTEX_MAX_LIGHTS + 32);
static_assert(offsetof(FrameUniforms, camera_position) == 64);
static_assert(offsetof(FrameUniforms, light_position) == 80);
static_assert(offsetof(FrameUniforms, ks) == 80 + 32 * WTEX_MAX_LIGHTS);
static_assert(offsetof(FrameUniforms, light_count) == 96 + 32 * WTEX_MAX_LIGHTS);
static_assert(sizeof(DecodePush) == 32);
}  // namespace wtex::runtime::gpu
#endif

#endif
