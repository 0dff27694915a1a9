// The atlas layout section: where each face's m x m patch lies in the texel
// atlas (docs/container.md, "atlas"). Corner 0 of a face maps to the patch
// origin, corner 1 to +x (origin + (m, 0)), corner 2 to +y (origin + (0, m));
// the triangle covers the upper-left half of its patch, as in the paper.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::container {

struct PatchOrigin {
  uint32_t x = 0;
  uint32_t y = 0;
  bool operator==(const PatchOrigin&) const = default;
};

// Faces may own patches of different sides (payload major 2, written only
// then): `size_classes` holds one class per face, side = 2^class, and
// patch_size is the largest side. Empty size_classes: every patch is
// patch_size (major 1, the layout of uniform files).
struct AtlasLayout {
  uint32_t patch_size = 0;  // m, the largest side when sizes are mixed
  uint32_t width = 0;       // atlas texels
  uint32_t height = 0;
  std::vector<PatchOrigin> origins;  // one per face
  std::vector<uint32_t> face_flags;  // one per face: kFaceUnobserved, kFaceSquarePatch, others 0
  std::vector<uint8_t> size_classes;  // empty, or one per face with at least two distinct values
  bool coded = false;  // written as payload major 3 (zstd-coded arrays); else major 1 or 2
  uint32_t face_count() const { return static_cast<uint32_t>(origins.size()); }
  bool mixed_sizes() const { return !size_classes.empty(); }
  // The side of face f's patch; f < face_count().
  uint32_t side(size_t f) const { return size_classes.empty() ? patch_size : 1u << size_classes[f]; }
  bool operator==(const AtlasLayout&) const = default;
};

Result<std::vector<uint8_t>> serialize_atlas(const AtlasLayout& atlas);
// payload_major is the section record's: 1 (uniform), 2 (mixed sizes) or 3 (coded).
Result<AtlasLayout> parse_atlas(std::span<const uint8_t> payload, const std::string& where,
                                uint16_t payload_major = 1);
// The payload major serialize_atlas's bytes need.
uint16_t atlas_payload_major(const AtlasLayout& atlas);
// A layout with per-face sides: uniform (size_classes empty, patch_size the
// side) when all sides are equal, else mixed. InvalidArgument unless every
// side is a power of two in 2..kMaxPatchSize and there is one per face.
Result<AtlasLayout> atlas_with_sides(AtlasLayout base, const std::vector<uint32_t>& sides);
// For the readers that handle one patch side only: Unsupported, naming the
// file and the tool, when the atlas mixes sides.
Status require_one_patch_side(const AtlasLayout& atlas, const std::string& name, const std::string& tool);

}  // namespace wtex::container
