#version 450
#extension GL_GOOGLE_include_directive : require
// Per-fragment reflection model of the container (eq. 2 over the lights that
// are on): K_d max(N·L, 0) + K_s lobe per light, zero when N·V <= 0, plus the
// decoded residual. Specialization constants remove the lobe and the residual
// for containers that have none.
#include "runtime_layout.h"
#include "brdf.glsl"

layout(constant_id = 0) const uint LOBE = WTEX_LOBE_SIMPLE;
layout(constant_id = 1) const bool HAS_RESIDUAL = true;
// The clamped bilinear patch lookup by the sampler's own linear filter (one
// fetch per image) instead of four texelFetch and the weights in the shader.
// Off only where the device cannot filter the float formats linearly
// (FrameRenderer checks the format features).
layout(constant_id = 2) const bool HW_FILTER = true;
// Atlas slots the residual sums (FrameUniforms.residual_weights): 1 for a
// residual decoded for this view, 2 for two grid samples decoded apart and
// blended here, so a view moving between the same two samples decodes
// nothing (runtime/viewer.h).
layout(constant_id = 3) const uint RESIDUAL_SLOTS = 1u;
// Lights that are on (frame.light_count), as a constant so the loop unrolls
// and each light's uniforms are loaded at a fixed offset: with a bound read
// from the uniform buffer llvmpipe indexes the light arrays per lane, which
// costs draw time (bench_draw_variants measures it; docs/performance.md).
// FrameRenderer builds the pipelines of a count on first use.
layout(constant_id = 4) const uint LIGHT_COUNT = 1u;
// The residual atlas layout (runtime/gpu_container.h): packed, slot k is
// layer k with the channels in RGB, one fetch per slot; otherwise (the
// tiled atlas) channel c of slot k is layer 3k + c, a fetch per channel.
// Packed saves fetches where a fetch costs more than its channels (a CPU
// device: each fetch runs the sampler's addressing and filtering once);
// docs/performance.md, "One fetch per residual slot", has the figures.
layout(constant_id = 5) const bool PACKED_RESIDUAL = false;
// Faces of mixed patch sides (docs/container.md §2.3.1): the shader-side
// bilinear takes the face's side from its patch square (mesh.vert);
// otherwise the frame-wide side, so a uniform atlas runs the same code.
layout(constant_id = 6) const bool MIXED_SIDES = false;

layout(std140, set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = 6) uniform sampler2D albedo;          // RGBA32F
layout(set = 0, binding = 7) uniform sampler2DArray residual;   // RGBA32F packed or R32F tiled (PACKED_RESIDUAL)

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 3) flat in uint v_face;
layout(location = 4) flat in vec2 v_origin;    // patch origin, texels
layout(location = 5) flat in vec4 v_patch_uv;  // first and last texel centre of the patch, atlas UV
layout(location = 0) out vec4 out_color;

void main() {
  // Bilinear lookup inside the face's own patch, exactly as wtex-eval's
  // image-space render (encoder/core/image_space_score.cpp): patch
  // coordinates are the barycentrics times m, texel centres sit at + 1/2,
  // and the footprint is clamped to the patch so edge fragments never read
  // the neighbour's patch. With f = clamp(local - 1/2, 0, m - 1) that is
  // the linear filter sampled at (origin + f + 1/2) / size, i.e. the UV
  // clamped to [first, last texel centre]: at the last centre the filter's
  // second tap (the neighbour) gets weight 0. m >= 2 (the atlas refuses
  // less) is the face's own side (mesh.vert sized v_patch_uv with it), so
  // a face of a mixed atlas never reads past its smaller patch.
  vec2 uvc = clamp(v_uv, v_patch_uv.xy, v_patch_uv.zw);
  vec4 w = vec4(0.0);
  ivec2 t00 = ivec2(0), t10 = ivec2(0), t01 = ivec2(0), t11 = ivec2(0);
  if (!HW_FILTER) {
    // Last minus first texel centre is m - 1 texels; rounded, as the UVs
    // carry float rounding (exact far below atlases of 2^20 texels).
    int m = MIXED_SIDES ? int(round((v_patch_uv.z - v_patch_uv.x) * float(frame.atlas_width))) + 1
                        : int(frame.patch_size);
    ivec2 origin = ivec2(v_origin);
    vec2 local = v_uv * vec2(frame.atlas_width, frame.atlas_height) - vec2(origin);
    vec2 f = clamp(local - 0.5, vec2(0.0), vec2(float(m - 1)));
    ivec2 i0 = min(ivec2(f), ivec2(m - 2));
    vec2 a = f - vec2(i0);
    t00 = origin + i0;
    t10 = t00 + ivec2(1, 0);
    t01 = t00 + ivec2(0, 1);
    t11 = t00 + ivec2(1, 1);
    // (1-ay)((1-ax) v00 + ax v10) + ay((1-ax) v01 + ax v11), the CPU's order.
    w = vec4((1.0 - a.y) * (1.0 - a.x), (1.0 - a.y) * a.x, a.y * (1.0 - a.x), a.y * a.x);
  }

  vec3 kd = HW_FILTER ? texture(albedo, uvc).rgb
                      : w.x * texelFetch(albedo, t00, 0).rgb + w.y * texelFetch(albedo, t10, 0).rgb +
                            w.z * texelFetch(albedo, t01, 0).rgb + w.w * texelFetch(albedo, t11, 0).rgb;
  // A zero normal cannot come from the reader (it rejects them), but an
  // interpolated one can cancel on a crease: fall back to no reflection.
  // normalize_or_zero and direction_or_zero (brdf.glsl) mirror common/brdf/angles.h
  // and are tested against it on lavapipe (tests/stability/brdf).
  vec3 n = normalize_or_zero(v_normal, kMinNormalLength);
  vec3 v = direction_or_zero(v_position, frame.camera_position.xyz);

  vec3 diffuse = vec3(0.0), specular = vec3(0.0);
  if (dot(n, v) > 0.0) {  // the camera sees the front: otherwise no reflection
    for (uint i = 0u; i < LIGHT_COUNT; ++i) {
      vec3 l = direction_or_zero(v_position, frame.light_position[i].xyz);
      vec3 li = frame.light_intensity[i].rgb;
      // The geometry does not depend on the channel: evaluate each term once
      // with K = 1 and scale by K_d / K_s per channel (the terms are linear in K).
      diffuse += li * kd * lambert(n, l, v, 1.0);
      if (LOBE == WTEX_LOBE_SIMPLE) specular += li * frame.ks.rgb * torrance_sparrow_simple(n, l, v, 1.0, frame.sigma);
      else if (LOBE == WTEX_LOBE_FULL)
        specular += li * frame.ks.rgb * torrance_sparrow_full(n, l, v, 1.0, frame.sigma, frame.eta);
    }
  }
  vec3 r = vec3(0.0);
  if (HAS_RESIDUAL && PACKED_RESIDUAL)
    for (uint k = 0u; k < RESIDUAL_SLOTS; ++k) {
      vec3 s = HW_FILTER ? texture(residual, vec3(uvc, float(k))).rgb
                         : w.x * texelFetch(residual, ivec3(t00, k), 0).rgb + w.y * texelFetch(residual, ivec3(t10, k), 0).rgb +
                               w.z * texelFetch(residual, ivec3(t01, k), 0).rgb +
                               w.w * texelFetch(residual, ivec3(t11, k), 0).rgb;
      r += frame.residual_weights[k] * s;
    }
  else if (HAS_RESIDUAL)
    for (uint k = 0u; k < RESIDUAL_SLOTS; ++k)
      for (int c = 0; c < 3; ++c) {
        int layer = 3 * int(k) + c;
        float s = HW_FILTER ? texture(residual, vec3(uvc, float(layer))).r
                            : w.x * texelFetch(residual, ivec3(t00, layer), 0).r +
                                  w.y * texelFetch(residual, ivec3(t10, layer), 0).r +
                                  w.z * texelFetch(residual, ivec3(t01, layer), 0).r +
                                  w.w * texelFetch(residual, ivec3(t11, layer), 0).r;
        r[c] += frame.residual_weights[k] * s;
      }

  vec3 color;
  if (frame.mode == WTEX_MODE_MODEL) color = diffuse + specular;
  else if (frame.mode == WTEX_MODE_RESIDUAL) color = 0.5 + r;  // signed: 0 shows as mid grey
  else if (frame.mode == WTEX_MODE_DIFFUSE) color = diffuse;
  else if (frame.mode == WTEX_MODE_SPECULAR) color = specular;
  else color = diffuse + specular + r;
  out_color = vec4(color, 1.0);
}
