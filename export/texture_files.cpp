#include "export/texture_files.h"

#include <system_error>

#include "common/image/exr_io.h"
#include "common/image/png_io.h"
#include "export/export_model.h"

namespace wtex::exporter {

Status write_atlas_textures(const AtlasTextures& t, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    return make_error(ErrorCode::Io, dir.string() + ": cannot create the textures folder" +
                                         (ec ? " (" + ec.message() + ")" : std::string(" (not a folder)")));
  WTEX_TRY(write_png(t.albedo, dir / "albedo.png", 8, TransferFunction::Srgb));
  WTEX_TRY(write_exr(t.albedo, dir / "albedo.exr"));
  if (t.residual && t.view) {
    const std::string n = std::to_string(*t.view);
    WTEX_TRY(write_exr(*t.residual, dir / ("residual_view" + n + ".exr")));
    WTEX_TRY(write_png(baked_base_color(t.albedo, *t.residual), dir / ("base_color_view" + n + ".png"), 8,
                       TransferFunction::Srgb));
  }
  return ok_status();
}

}  // namespace wtex::exporter
