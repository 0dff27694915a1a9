// Texel atlas: every face owns an m×m patch. A triangle covers the
// patch's upper-left half (texels with x + y <= m − 1, paper §3.1 / Fig. 4):
// texel (x, y) sits at barycentric offsets s = (x + ½)/m along v0→v1 and
// t = (y + ½)/m along v0→v2, so P = v0 + s (v1 − v0) + t (v2 − v0). The
// lower-right half carries no measurement; it is filled by mirroring the
// used half across the anti-diagonal (see mirror_texel) so that it adds no
// edges for the wavelet to pay for. A texel session's one face is a square
// patch instead (square_patches): every texel carries data, none is mirrored.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "common/core/result.h"

namespace wtex::encoder {

struct AtlasLayout {
  int patch_size = 16;  // m; with mixed sides, the largest
  size_t faces = 0;
  int columns = 0;  // patches per atlas row (one side)
  int rows = 0;
  bool square_patches = false;  // texel sessions: the whole m×m patch is used
  // Per-face layout (`--texel-density auto`, docs/container.md §2.3.1): per
  // face its side, its patch's origin, and where its m² texels start in the
  // per-texel arrays (faces + 1 entries); patches lie inside squares of
  // packing_cell texels. All empty for the row-major layout of one side.
  // The sides may all be equal (then the container's atlas is uniform).
  std::vector<uint16_t> sides;
  std::vector<glm::ivec2> origins;
  std::vector<size_t> first_texels;
  int mixed_width = 0, mixed_height = 0, packing_cell = 0;

  bool mixed() const { return !sides.empty(); }
  // The side of the squares the compact albedo coder transforms: each holds
  // whole patches.
  int albedo_tile() const { return mixed() ? packing_cell : patch_size; }
  int side(size_t face) const { return mixed() ? sides[face] : patch_size; }
  int width() const { return mixed() ? mixed_width : columns * patch_size; }
  int height() const { return mixed() ? mixed_height : rows * patch_size; }
  // Top-left atlas texel of a face's patch (row-major packing for one side).
  glm::ivec2 patch_origin(size_t face) const;
  // Face f's texels are [first_texel(f), first_texel(f) + side(f)²) of the
  // per-texel arrays, row-major within the patch.
  size_t first_texel(size_t face) const {
    return mixed() ? first_texels[face] : face * static_cast<size_t>(patch_size) * patch_size;
  }
  size_t texel_count() const { return first_texel(faces); }
  size_t patch_texels(size_t face) const { return static_cast<size_t>(side(face)) * side(face); }
  // Whether texel (x, y) of a patch of side m carries data (else it mirrors one that does).
  bool texel_used(int x, int y, int m) const;
  // The used texel that (x, y) takes its value from (itself when used).
  glm::ivec2 source_texel(int x, int y, int m) const;
};

// A near-square grid of patches. InvalidArgument for m < 2 or no faces.
Result<AtlasLayout> make_atlas_layout(size_t faces, int patch_size);
// The smallest packing cell of a per-face layout. The compact albedo coder
// transforms squares of this side, so patches smaller than it share one
// transform with their neighbours in face order (with one square per
// side-2 patch it could not transform at all).
inline constexpr int kMinPackingCell = 16;

// One side per face, each a power of two in 2..256: the row-major layout of
// one side when they are all equal and at least kMinPackingCell, else a
// per-face one packed by pack_mixed_atlas in cells of at least kMinPackingCell.
Result<AtlasLayout> make_atlas_layout(const std::vector<uint32_t>& sides);

// True for texels in the triangle's half of the patch.
inline bool texel_in_triangle(int x, int y, int m) { return x + y <= m - 1; }

// Barycentric offsets (s, t) of a texel centre: P = v0 + s e1 + t e2.
inline glm::vec2 texel_barycentric(int x, int y, int m) {
  return {(static_cast<float>(x) + 0.5f) / static_cast<float>(m),
          (static_cast<float>(y) + 0.5f) / static_cast<float>(m)};
}

// The used texel that an unused texel (x + y >= m) copies: its reflection
// across the anti-diagonal x + y = m − 1, i.e. (m − 1 − y, m − 1 − x).
// Used texels map to themselves.
inline glm::ivec2 mirror_texel(int x, int y, int m) {
  if (texel_in_triangle(x, y, m)) return {x, y};
  return {m - 1 - y, m - 1 - x};
}

// Number of used texels in one patch: m(m + 1)/2.
inline size_t used_texels_per_patch(int m) { return static_cast<size_t>(m) * (m + 1) / 2; }

}  // namespace wtex::encoder
