// wtex-export --textures DIR: the atlases as image files (docs/export.md).
#pragma once

#include <filesystem>
#include <optional>

#include "common/core/result.h"
#include "common/image/image.h"

namespace wtex::exporter {

struct AtlasTextures {
  ImageF albedo;                   // linear RGB
  std::optional<ImageF> residual;  // with --view: signed, linear RGB
  std::optional<uint32_t> view;
};

// albedo.png (8-bit sRGB, what the glTF embeds without --view) and
// albedo.exr (float); with a view, residual_view<N>.exr (signed float: a PNG
// cannot hold negative values) and base_color_view<N>.png. Creates DIR.
Status write_atlas_textures(const AtlasTextures& t, const std::filesystem::path& dir);

}  // namespace wtex::exporter
