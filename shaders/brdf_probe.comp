#version 450
#extension GL_GOOGLE_include_directive : require
// Test probe: evaluates the GLSL BRDF terms on a list of (N, L, V, K, σ, η)
// cases so tests/runtime can compare them with common/brdf on lavapipe.
#include "brdf.glsl"

layout(local_size_x = 64) in;
// Per case 12 floats: n.xyz, l.xyz, v.xyz, k, sigma, eta.
layout(std430, set = 0, binding = 0) readonly buffer Cases { float cases[]; };
// Per case 4 floats: lambert, simple, full, angle_between(n, l).
layout(std430, set = 0, binding = 1) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Push { uint count; } pc;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  uint b = 12u * i;
  vec3 n = vec3(cases[b], cases[b + 1u], cases[b + 2u]);
  vec3 l = vec3(cases[b + 3u], cases[b + 4u], cases[b + 5u]);
  vec3 v = vec3(cases[b + 6u], cases[b + 7u], cases[b + 8u]);
  float k = cases[b + 9u], sigma = cases[b + 10u], eta = cases[b + 11u];
  results[4u * i] = lambert(n, l, v, k);
  results[4u * i + 1u] = torrance_sparrow_simple(n, l, v, k, sigma);
  results[4u * i + 2u] = torrance_sparrow_full(n, l, v, k, sigma, eta);
  results[4u * i + 3u] = angle_between(n, l);
}
