// Texel density that follows the images (`--texel-density auto`, issue 22):
// each face's patch side is chosen from the largest footprint, in pixels,
// that the face has in any view, so that its used texels (m(m+1)/2, the
// triangle's half of the patch) follow the pixels of its best view.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>

#include "common/core/result.h"
#include "common/mesh/mesh.h"
#include "common/session/session.h"

namespace wtex::encoder {

// The patch sides `auto` chooses from: powers of two in [kMinAutoSide, kMaxAutoSide].
inline constexpr int kMinAutoSide = 2;
inline constexpr int kMaxAutoSide = 32;

// Per face, the largest area in pixels of its projection over the views
// (object → camera poses) where it lies in front of the camera and faces it,
// clipped to the image rectangle. 0 for a face that no view sees. Occlusion
// is not tested: a hidden face keeps the footprint it would have. Faces
// run on `threads` (<= 0: all cores).
std::vector<double> face_footprints_px(const Mesh& mesh, const Intrinsics& intrinsics,
                                       const std::vector<glm::dmat4>& poses, int threads = 0);

// Used texels per best-view pixel that `auto` aims at (--texels-per-pixel).
// One texel per pixel re-renders a face's best view by resampling its
// texels at their own spacing, and blurs it: on fish at m = 16's bytes auto
// lost 0.46 dB of image PSNR to m = 16 at 1, 0.03 dB at 2 (about m = 16's
// texel count, moved to the faces seen large), and gained 0.07 dB at 4 in
// 1.5x the encode time (docs/performance.md, "Texel density from the views").
// A million-face scan, about a pixel per face, keeps the minimum side at 2.
inline constexpr double kDefaultTexelsPerPixel = 2.0;
// The range --texels-per-pixel accepts.
inline constexpr double kMinTexelsPerPixel = 0.125, kMaxTexelsPerPixel = 16.0;

// The power of two m in [kMinAutoSide, kMaxAutoSide] whose used texels
// m(m+1)/2 are nearest to `pixels` × `texels_per_pixel` on a log scale; a
// face no view sees (pixels <= 0) gets the minimum.
int auto_patch_side(double pixels, double texels_per_pixel = kDefaultTexelsPerPixel);

std::vector<uint32_t> auto_patch_sides(const std::vector<double>& footprints_px,
                                       double texels_per_pixel = kDefaultTexelsPerPixel);

// A mixed-size atlas: patches of power-of-two sides packed without overlap.
// Cells of side C = max(M, min_cell) (M the largest side) form a near-square
// grid; a cell is split into four quarters as often as smaller patches need
// (faces placed largest first, each side's faces in face order, so every cell
// fills completely before the next starts). Width and height are multiples of C.
struct MixedAtlas {
  uint32_t largest = 0;  // M
  uint32_t cell = 0;     // C
  uint32_t width = 0, height = 0;
  std::vector<glm::uvec2> origins;  // per face
};
// InvalidArgument for no faces, a side that is not a power of two >= 2, or
// a min_cell that is not 0 or a power of two.
Result<MixedAtlas> pack_mixed_atlas(const std::vector<uint32_t>& sides, uint32_t min_cell = 0);

// Texel samples (faces × used texels) of a layout: the work and the storage
// the residual tensor scales with.
uint64_t used_texel_count(const std::vector<uint32_t>& sides);

}  // namespace wtex::encoder
