// Per-texel surface geometry of the atlas: the 3-D point and the
// interpolated, normalised normal at every used texel centre.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "common/mesh/mesh.h"
#include "encoder/core/atlas.h"

namespace wtex::encoder {

enum TexelFlags : uint8_t {
  kTexelUsed = 1,         // inside the triangle's half of the patch
  kTexelDegenerate = 2,   // zero-area face or zero-length normal: no usable normal
};

struct TexelGeometry {
  AtlasLayout atlas;
  // Every face's m × m texels (atlas.first_texel), row-major within a patch
  // (index y·m + x, m the face's side). Unused texels
  // hold their mirror partner's point and normal, so code that walks the
  // whole patch still sees finite values.
  std::vector<glm::vec3> position;
  std::vector<glm::vec3> normal;           // unit length where usable
  std::vector<glm::vec3> face_normal;      // one per face, unit or zero (degenerate)
  std::vector<uint8_t> flags;              // TexelFlags per texel

  size_t index(size_t face, int x, int y) const {
    return atlas.first_texel(face) + static_cast<size_t>(y) * atlas.side(face) + x;
  }
  bool usable(size_t i) const { return (flags[i] & kTexelUsed) && !(flags[i] & kTexelDegenerate); }
};

TexelGeometry compute_texel_geometry(const Mesh& mesh, const AtlasLayout& atlas);

}  // namespace wtex::encoder
