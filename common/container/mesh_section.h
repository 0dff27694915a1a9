// The mesh section: the triangle mesh the atlas patches map onto, embedded so
// that a container is self-contained (docs/container.md, "mesh").
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::container {

// Plain arrays, never a padded vec3: positions[3*v + k] is coordinate k of
// vertex v. The same layout goes to the GPU as a float buffer.
struct MeshData {
  uint32_t vertex_count = 0;
  std::vector<float> positions;   // 3 per vertex, finite
  std::vector<float> normals;     // empty, or 3 per vertex, finite and non-zero
  std::vector<float> corner_uvs;  // empty, or 6 per face: (u, v) of corners 0, 1, 2
  std::vector<uint32_t> indices;  // 3 per face, each < vertex_count
  uint32_t face_count() const { return static_cast<uint32_t>(indices.size() / 3); }
  bool operator==(const MeshData&) const = default;
};

Result<std::vector<uint8_t>> serialize_mesh(const MeshData& mesh);
Result<MeshData> parse_mesh(std::span<const uint8_t> payload, const std::string& where);

}  // namespace wtex::container
