#version 450
#extension GL_GOOGLE_include_directive : require
// Test probe of tests/stability/brdf: evaluates the GLSL BRDF terms and the
// shading-input helpers of brdf.glsl on hard cases (grazing, back-facing,
// L = −V, N·H → 1, tiny and huge σ, K_s = 0, lights at zero distance,
// zero-length normals) so the test can compare them with common/brdf.
#include "brdf.glsl"

layout(local_size_x = 64) in;
// Per case 16 floats: n.xyz, l.xyz, v.xyz, k, sigma, eta, p.xyz, mode.
//  mode 0: l and v are directions, used as given (they may be unnormalised);
//  mode 1: the shading-input path of shade.frag: n is an interpolated normal,
//          l and v are the light and camera positions, p the surface point;
//          N = normalize_or_zero(n), L = direction_or_zero(p, l), V likewise.
layout(std430, set = 0, binding = 0) readonly buffer Cases { float cases[]; };
// Per case 8 floats: lambert, simple, full, angle_between(N, L), N.xyz, |L|.
layout(std430, set = 0, binding = 1) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Push { uint count; } pc;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  uint b = 16u * i;
  vec3 n = vec3(cases[b], cases[b + 1u], cases[b + 2u]);
  vec3 l = vec3(cases[b + 3u], cases[b + 4u], cases[b + 5u]);
  vec3 v = vec3(cases[b + 6u], cases[b + 7u], cases[b + 8u]);
  float k = cases[b + 9u], sigma = cases[b + 10u], eta = cases[b + 11u];
  vec3 p = vec3(cases[b + 12u], cases[b + 13u], cases[b + 14u]);
  if (cases[b + 15u] == 1.0) {
    n = normalize_or_zero(n, kMinNormalLength);
    l = direction_or_zero(p, l);
    v = direction_or_zero(p, v);
  }
  uint o = 8u * i;
  results[o] = lambert(n, l, v, k);
  results[o + 1u] = torrance_sparrow_simple(n, l, v, k, sigma);
  results[o + 2u] = torrance_sparrow_full(n, l, v, k, sigma, eta);
  results[o + 3u] = angle_between(n, l);
  results[o + 4u] = n.x;
  results[o + 5u] = n.y;
  results[o + 6u] = n.z;
  results[o + 7u] = length(l);
}
