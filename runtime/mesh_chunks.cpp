#include "runtime/mesh_chunks.h"

#include <algorithm>
#include <cstddef>

namespace wtex::runtime {

namespace {
constexpr uint64_t kWorstBytesPerFace = 3 * 3 * sizeof(float);  // three new vertices' positions (or normals)

template <typename T>
uint64_t bytes(const std::vector<T>& v) {
  return uint64_t(v.size()) * sizeof(T);
}

template <typename T>
void append(std::vector<T>& dst, const std::vector<T>& src, size_t first, size_t count) {
  dst.insert(dst.end(), src.begin() + std::ptrdiff_t(first), src.begin() + std::ptrdiff_t(first + count));
}
}  // namespace

uint32_t faces_per_mesh_chunk(uint64_t binding_bytes) {
  return uint32_t(std::clamp<uint64_t>(binding_bytes / kWorstBytesPerFace, 1, UINT32_MAX));
}

bool mesh_fits_one_binding(const MeshArrays& m, uint64_t binding_bytes) {
  for (uint64_t b : {bytes(m.positions), bytes(m.normals), bytes(m.corner_uvs), bytes(m.indices), bytes(m.origins),
                     bytes(m.sides)})
    if (b > binding_bytes) return false;
  return true;
}

std::vector<MeshChunk> split_mesh(const MeshArrays& m, uint64_t binding_bytes) {
  const uint32_t faces = uint32_t(m.indices.size() / 3), per = faces_per_mesh_chunk(binding_bytes);
  std::vector<MeshChunk> chunks;
  // Global vertex -> this chunk's, UINT32_MAX where the chunk has none yet;
  // reset through `used` so each chunk costs its own size, not the mesh's.
  std::vector<uint32_t> local(m.positions.size() / 3, UINT32_MAX), used;
  for (uint32_t f0 = 0; f0 < faces; f0 += per) {
    MeshChunk c;
    c.first_face = f0;
    c.face_count = std::min(per, faces - f0);
    MeshArrays& a = c.arrays;
    for (size_t i = 3 * size_t(f0); i < 3 * size_t(f0 + c.face_count); ++i) {
      const uint32_t v = m.indices[i];
      if (local[v] == UINT32_MAX) {
        local[v] = uint32_t(used.size());
        used.push_back(v);
        append(a.positions, m.positions, 3 * size_t(v), 3);
        append(a.normals, m.normals, 3 * size_t(v), 3);
      }
      a.indices.push_back(local[v]);
    }
    append(a.corner_uvs, m.corner_uvs, 6 * size_t(f0), 6 * size_t(c.face_count));
    append(a.origins, m.origins, 2 * size_t(f0), 2 * size_t(c.face_count));
    if (!m.sides.empty()) append(a.sides, m.sides, f0, c.face_count);
    for (uint32_t v : used) local[v] = UINT32_MAX;
    used.clear();
    chunks.push_back(std::move(c));
  }
  return chunks;
}

}  // namespace wtex::runtime
