#include "encoder/core/atlas.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "encoder/core/texel_density.h"

namespace wtex::encoder {

glm::ivec2 AtlasLayout::patch_origin(size_t face) const {
  if (mixed()) return origins[face];
  // columns > 0 is guaranteed by make_atlas_layout.
  const size_t c = static_cast<size_t>(columns);
  return {static_cast<int>(face % c) * patch_size, static_cast<int>(face / c) * patch_size};
}

Result<AtlasLayout> make_atlas_layout(size_t faces, int patch_size) {
  if (patch_size < 2 || patch_size > 256)
    return make_error(ErrorCode::InvalidArgument,
                      "patch size m = " + std::to_string(patch_size) + " is outside 2..256");
  if (faces == 0) return make_error(ErrorCode::InvalidArgument, "atlas for a mesh with no faces");
  if (faces > (1u << 24))
    return make_error(ErrorCode::LimitExceeded, std::to_string(faces) + " faces is above the 16M limit");
  AtlasLayout a;
  a.patch_size = patch_size;
  a.faces = faces;
  a.columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(faces))));
  // columns >= 1 because faces >= 1, so the division is safe.
  a.rows = static_cast<int>((faces + static_cast<size_t>(a.columns) - 1) / static_cast<size_t>(a.columns));
  return a;
}

Result<AtlasLayout> make_atlas_layout(const std::vector<uint32_t>& sides) {
  if (sides.empty()) return make_error(ErrorCode::InvalidArgument, "atlas for a mesh with no faces");
  const bool one_side = std::all_of(sides.begin(), sides.end(), [&](uint32_t s) { return s == sides.front(); });
  auto base = make_atlas_layout(sides.size(), static_cast<int>(std::min<uint32_t>(sides.front(), 257)));
  if (!base.ok() || (one_side && sides.front() >= static_cast<uint32_t>(kMinPackingCell))) return base;
  auto packed = pack_mixed_atlas(sides, kMinPackingCell);
  if (!packed.ok()) return packed.error();
  AtlasLayout a = std::move(base.value());
  a.patch_size = static_cast<int>(packed->largest);
  if (a.patch_size > 256)
    return make_error(ErrorCode::InvalidArgument, "patch size m = " + std::to_string(a.patch_size) + " is outside 2..256");
  a.mixed_width = static_cast<int>(packed->width);
  a.mixed_height = static_cast<int>(packed->height);
  a.packing_cell = static_cast<int>(packed->cell);
  a.sides.reserve(sides.size());
  a.origins.reserve(sides.size());
  a.first_texels.reserve(sides.size() + 1);
  size_t first = 0;
  for (size_t f = 0; f < sides.size(); ++f) {
    a.sides.push_back(static_cast<uint16_t>(sides[f]));  // <= 256: the largest is checked above
    a.origins.push_back(glm::ivec2(packed->origins[f]));
    a.first_texels.push_back(first);
    first += size_t{sides[f]} * sides[f];
  }
  a.first_texels.push_back(first);
  return a;
}

bool AtlasLayout::texel_used(int x, int y, int m) const { return square_patches || texel_in_triangle(x, y, m); }

glm::ivec2 AtlasLayout::source_texel(int x, int y, int m) const {
  return square_patches ? glm::ivec2(x, y) : mirror_texel(x, y, m);
}

}  // namespace wtex::encoder
