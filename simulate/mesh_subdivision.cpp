#include "simulate/mesh_subdivision.h"

#include <unordered_map>

#include <glm/geometric.hpp>

namespace wtex::sim {

namespace {

// Appends the midpoint vertex of edge (a, b) and returns its index.
uint32_t add_midpoint(Mesh& out, const Mesh& in, uint32_t a, uint32_t b) {
  out.positions.push_back(0.5f * (in.positions[a] + in.positions[b]));
  const glm::vec3 n = in.normals[a] + in.normals[b];
  const float len = glm::length(n);
  // Opposite unit normals sum to zero (a fold): keep the first one's
  // direction rather than divide by zero.
  out.normals.push_back(len > 1e-12f ? n / len : in.normals[a]);
  if (in.has_texcoords()) out.texcoords.push_back(0.5f * (in.texcoords[a] + in.texcoords[b]));
  return static_cast<uint32_t>(out.positions.size() - 1);
}

}  // namespace

Mesh subdivide_midpoint(const Mesh& in) {
  Mesh out;
  out.positions = in.positions;
  out.normals = in.normals;
  out.texcoords = in.texcoords;
  out.base_color_factor = in.base_color_factor;
  out.base_color = in.base_color;
  out.indices.reserve(in.indices.size() * 4);
  // Keyed by the unordered vertex pair: both triangles of an edge find the
  // same midpoint.
  std::unordered_map<uint64_t, uint32_t> midpoints;
  midpoints.reserve(in.indices.size());
  auto midpoint = [&](uint32_t a, uint32_t b) {
    const uint64_t key = (static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
    auto [it, inserted] = midpoints.try_emplace(key, 0u);
    if (inserted) it->second = add_midpoint(out, in, std::min(a, b), std::max(a, b));
    return it->second;
  };
  for (size_t t = 0; t < in.triangle_count(); ++t) {
    const uint32_t a = in.indices[3 * t], b = in.indices[3 * t + 1], c = in.indices[3 * t + 2];
    const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    // Counter-clockwise like the parent: three corners, then the centre.
    for (uint32_t v : {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca}) out.indices.push_back(v);
  }
  return out;
}

Mesh subdivide_midpoint(const Mesh& mesh, int levels) {
  Mesh out = mesh;
  for (int i = 0; i < levels; ++i) out = subdivide_midpoint(out);
  return out;
}

}  // namespace wtex::sim
