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

struct AtlasLayout {
  uint32_t patch_size = 0;  // m
  uint32_t width = 0;       // atlas texels
  uint32_t height = 0;
  std::vector<PatchOrigin> origins;  // one per face
  std::vector<uint32_t> face_flags;  // one per face: kFaceUnobserved, kFaceSquarePatch, others 0
  uint32_t face_count() const { return static_cast<uint32_t>(origins.size()); }
  bool operator==(const AtlasLayout&) const = default;
};

Result<std::vector<uint8_t>> serialize_atlas(const AtlasLayout& atlas);
Result<AtlasLayout> parse_atlas(std::span<const uint8_t> payload, const std::string& where);

}  // namespace wtex::container
