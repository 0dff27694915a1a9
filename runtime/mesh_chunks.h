// The draw's mesh arrays cut into chunks of consecutive faces, each array
// of a chunk within one storage binding (maxStorageBufferRange: 128 MiB on
// lavapipe), for meshes whose arrays exceed one (the corner UVs, 24 bytes a
// face, first, at about 5.6 million faces). Vulkan-free: FrameRenderer
// draws each chunk with its own descriptor set (runtime/gpu_container.h).
#pragma once

#include <cstdint>
#include <vector>

namespace wtex::runtime {

// The per-face and per-vertex arrays mesh.vert reads. Per vertex:
// positions and normals (3 floats); per face: indices (3, into this
// chunk's vertices), corner UVs (6 floats), origins (2) and, for mixed
// atlases, sides (1; empty otherwise).
struct MeshArrays {
  std::vector<float> positions, normals, corner_uvs;
  std::vector<uint32_t> indices, origins, sides;
};

struct MeshChunk {
  uint32_t first_face = 0, face_count = 0;
  MeshArrays arrays;  // faces first_face .. first_face + face_count - 1, vertices re-indexed
};

// The faces one chunk holds so that none of its arrays exceeds
// `binding_bytes`: the positions are the bound (up to 3 new vertices of 12
// bytes each a face: 36 bytes). At least 1.
uint32_t faces_per_mesh_chunk(uint64_t binding_bytes);

// Whether every array of `mesh` fits one binding of `binding_bytes`.
bool mesh_fits_one_binding(const MeshArrays& mesh, uint64_t binding_bytes);

// `mesh` in chunks of faces_per_mesh_chunk(binding_bytes) faces (the last
// one shorter), each with only the vertices its faces use, in the order
// they first appear. The faces keep their order and attributes, so drawing
// the chunks one after another draws the same triangles.
std::vector<MeshChunk> split_mesh(const MeshArrays& mesh, uint64_t binding_bytes);

}  // namespace wtex::runtime
