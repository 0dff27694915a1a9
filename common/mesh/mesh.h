// Mesh: the project's triangle mesh, produced only by the validating glTF
// adapter (gltf_io.h) or by code that builds one and calls validate_mesh.
// All positions and normals are in object coordinates (every glTF node
// transform already applied); sentinels such as -1 never appear.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/core/result.h"
#include "common/image/image.h"

namespace wtex {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;    // unit length, one per position
  std::vector<glm::vec2> texcoords;  // empty, or one per position (glTF: v down)
  std::vector<uint32_t> indices;     // 3 per triangle, counter-clockwise = front
  // Linear RGBA multiplier of the base colour (glTF baseColorFactor).
  glm::vec4 base_color_factor{1.0f, 1.0f, 1.0f, 1.0f};
  // Decoded base-colour texture, linear float (sRGB already removed), if the
  // first primitive's material has one and texcoords exist.
  std::optional<ImageF> base_color;

  size_t vertex_count() const { return positions.size(); }
  size_t triangle_count() const { return indices.size() / 3; }
  bool has_texcoords() const { return !texcoords.empty(); }
};

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
};

// Axis-aligned bounds of the positions; all zero for an empty mesh.
Bounds compute_bounds(const Mesh& mesh);

// Area-weighted vertex normals (sum of unnormalised face cross products).
// Vertices touched only by zero-area faces get (0, 0, 1) so the result is
// always unit length; the count of such vertices goes to *degenerate_vertices.
std::vector<glm::vec3> compute_area_weighted_normals(const std::vector<glm::vec3>& positions,
                                                     const std::vector<uint32_t>& indices,
                                                     size_t* degenerate_vertices = nullptr);

// Checks the invariants above: non-empty, indices a multiple of 3 and in
// range, finite positions/normals/texcoords, attribute counts match.
// Errors name `what` (usually the source file).
Status validate_mesh(const Mesh& mesh, const std::string& what);

}  // namespace wtex
