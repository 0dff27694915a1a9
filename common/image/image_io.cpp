#include "common/image/image_io.h"

#include <algorithm>
#include <cctype>

#include "common/image/exr_io.h"

namespace wtex {

Result<ImageFileFormat> image_format_from_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".exr") return ImageFileFormat::Exr;
  if (ext == ".png") return ImageFileFormat::Png;
  return make_error(ErrorCode::InvalidArgument,
                    path.string() + ": unknown image extension '" + ext + "' (expected .exr or .png)");
}

const char* image_format_name(ImageFileFormat format) {
  return format == ImageFileFormat::Exr ? "exr" : "png";
}

Result<ImageF> read_image(const std::filesystem::path& path, TransferFunction tf) {
  auto format = image_format_from_path(path);
  if (!format) return format.error();
  if (*format == ImageFileFormat::Exr) return read_exr(path);
  return read_png(path, tf);
}

Status write_image(const ImageF& image, const std::filesystem::path& path, int bit_depth,
                   TransferFunction tf, ExrCompression compression) {
  auto format = image_format_from_path(path);
  if (!format) return format.error();
  if (*format == ImageFileFormat::Exr) {
    if (bit_depth != 32 || tf != TransferFunction::Linear)
      return make_error(ErrorCode::InvalidArgument,
                        path.string() + ": EXR files are float32 linear (bit depth 32, transfer "
                                        "'linear'), got bit depth " +
                            std::to_string(bit_depth) + ", transfer '" +
                            transfer_function_name(tf) + "'");
    return write_exr(image, path, compression);
  }
  return write_png(image, path, bit_depth, tf);
}

}  // namespace wtex
