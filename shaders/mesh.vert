#version 450
#extension GL_GOOGLE_include_directive : require
// Per-face vertex pulling: vertex 3f+k is corner k of face f, so every face
// carries its own atlas UVs (the atlas is not continuous across faces).
#include "runtime_layout.h"

layout(std140, set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(std430, set = 0, binding = 1) readonly buffer Positions { float positions[]; };
layout(std430, set = 0, binding = 2) readonly buffer Normals { float normals[]; };
layout(std430, set = 0, binding = 3) readonly buffer Indices { uint indices[]; };
layout(std430, set = 0, binding = 4) readonly buffer CornerUvs { float corner_uvs[]; };
// Patch origin (x, y) per face.
layout(std430, set = 0, binding = 5) readonly buffer Origins { uint origins[]; };
// Atlases of mixed patch sides (docs/container.md §2.3.1): each face's own
// side m, one uint per face. Off (one side for all), the binding is a
// placeholder never read and the side is frame.patch_size, so the uniform
// case runs the code it ran before the mixed case existed.
layout(constant_id = 0) const bool MIXED_SIDES = false;
layout(std430, set = 0, binding = 8) readonly buffer Sides { uint sides[]; };

layout(location = 0) out vec3 v_position;  // object space
layout(location = 1) out vec3 v_normal;    // object space, not normalized
layout(location = 2) out vec2 v_uv;        // atlas UV of the fragment
layout(location = 3) flat out uint v_face;
// The face's patch: origin in texels (xy) and, in atlas UV, the square of
// texel centres a clamped bilinear lookup may sample (shade.frag), with
// the face's own side m in a mixed atlas.
layout(location = 4) flat out vec2 v_origin;
layout(location = 5) flat out vec4 v_patch_uv;

void main() {
  uint face = uint(gl_VertexIndex) / 3u;
  uint vi = indices[gl_VertexIndex];
  vec3 p = vec3(positions[3u * vi], positions[3u * vi + 1u], positions[3u * vi + 2u]);
  v_position = p;
  v_normal = vec3(normals[3u * vi], normals[3u * vi + 1u], normals[3u * vi + 2u]);
  v_uv = vec2(corner_uvs[2u * gl_VertexIndex], corner_uvs[2u * gl_VertexIndex + 1u]);
  v_face = face;
  // Per face, not per fragment: the fragment shader then reads no buffer.
  vec2 origin = vec2(origins[2u * face], origins[2u * face + 1u]);
  vec2 atlas = vec2(frame.atlas_width, frame.atlas_height);  // >= 1 (the reader checks the atlas)
  float m = float(MIXED_SIDES ? sides[face] : frame.patch_size);
  v_origin = origin;
  v_patch_uv = vec4((origin + 0.5) / atlas, (origin + m - 0.5) / atlas);
  gl_Position = frame.view_proj * vec4(p, 1.0);
}
