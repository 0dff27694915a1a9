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

layout(std140, set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(std430, set = 0, binding = 5) readonly buffer Origins { uint origins[]; };
layout(set = 0, binding = 6) uniform sampler2D albedo;          // RGBA32F, read with texelFetch
layout(set = 0, binding = 7) uniform sampler2DArray residual;   // R32F, layer = channel

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 3) flat in uint v_face;
layout(location = 0) out vec4 out_color;

// Unit vector from a to b, or zero when they coincide (no direction, no light).
vec3 direction_or_zero(vec3 from, vec3 to) {
  vec3 d = to - from;
  float len2 = dot(d, d);
  if (!(len2 > 1e-20)) return vec3(0.0);
  return d / sqrt(len2);  // len2 > 0 checked above
}

void main() {
  // Nearest texel of the face's own patch: clamp keeps edge fragments from
  // reading the neighbour's patch.
  ivec2 origin = ivec2(origins[2u * v_face], origins[2u * v_face + 1u]);
  ivec2 texel = ivec2(floor(v_uv * vec2(frame.atlas_width, frame.atlas_height)));
  texel = clamp(texel, origin, origin + ivec2(int(frame.patch_size) - 1));

  vec3 kd = texelFetch(albedo, texel, 0).rgb;
  // A zero normal cannot come from the reader (it rejects them), but an
  // interpolated one can cancel on a crease: fall back to no reflection.
  float nlen = length(v_normal);
  vec3 n = nlen > 1e-20 ? v_normal / nlen : vec3(0.0);
  vec3 v = direction_or_zero(v_position, frame.camera_position.xyz);

  vec3 diffuse = vec3(0.0), specular = vec3(0.0);
  if (dot(n, v) > 0.0) {  // the camera sees the front: otherwise no reflection
    for (uint i = 0u; i < frame.light_count; ++i) {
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
  if (HAS_RESIDUAL)
    for (int c = 0; c < 3; ++c) r[c] = texelFetch(residual, ivec3(texel, c), 0).r;

  vec3 color;
  if (frame.mode == WTEX_MODE_MODEL) color = diffuse + specular;
  else if (frame.mode == WTEX_MODE_RESIDUAL) color = 0.5 + r;  // signed: 0 shows as mid grey
  else if (frame.mode == WTEX_MODE_DIFFUSE) color = diffuse;
  else if (frame.mode == WTEX_MODE_SPECULAR) color = specular;
  else color = diffuse + specular + r;
  out_color = vec4(color, 1.0);
}
