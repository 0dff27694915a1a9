#include "encoder/core/atlas.h"

#include <cmath>
#include <string>

namespace wtex::encoder {

glm::ivec2 AtlasLayout::patch_origin(size_t face) const {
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

bool AtlasLayout::texel_used(int x, int y) const { return square_patches || texel_in_triangle(x, y, patch_size); }

glm::ivec2 AtlasLayout::source_texel(int x, int y) const {
  return square_patches ? glm::ivec2(x, y) : mirror_texel(x, y, patch_size);
}

size_t AtlasLayout::used_texels() const { return square_patches ? texels_per_patch() : used_texels_per_patch(patch_size); }

}  // namespace wtex::encoder
