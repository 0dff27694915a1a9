// Format dispatch by file extension for the places (sessions, tools) that
// accept either EXR or PNG.
#pragma once

#include <filesystem>
#include <string>

#include "common/core/result.h"
#include "common/image/exr_io.h"
#include "common/image/image.h"
#include "common/image/png_io.h"

namespace wtex {

enum class ImageFileFormat { Exr, Png };

// ".exr" / ".png" (case-insensitive); InvalidArgument naming the path otherwise.
Result<ImageFileFormat> image_format_from_path(const std::filesystem::path& path);
const char* image_format_name(ImageFileFormat format);  // "exr" / "png"

// EXR: `tf` is ignored (EXR is linear by definition). PNG: decoded with `tf`.
Result<ImageF> read_image(const std::filesystem::path& path, TransferFunction tf);

// EXR: float32, `bit_depth` must be 32 and `tf` Linear, written with
// `compression`. PNG: bit_depth 8 or 16 (`compression` does not apply).
Status write_image(const ImageF& image, const std::filesystem::path& path, int bit_depth,
                   TransferFunction tf, ExrCompression compression = ExrCompression::Zip);

}  // namespace wtex
