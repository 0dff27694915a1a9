// PNG I/O (8 and 16 bit, gray/gray+alpha/RGB/RGBA) via libpng with a declared
// transfer function. Alpha is always stored linearly (PNG spec).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "common/core/result.h"
#include "common/image/image.h"

namespace wtex {

enum class TransferFunction {
  Linear,  // code / max_code is the linear value
  Srgb,    // code / max_code is sRGB-encoded; decoded with the exact EOTF
};

// "linear" / "srgb".
const char* transfer_function_name(TransferFunction tf);
// Parses "linear" / "srgb" (exact, lower case); InvalidArgument otherwise.
Result<TransferFunction> parse_transfer_function(const std::string& name);

struct PngInfo {
  int width = 0;
  int height = 0;
  int channels = 0;
  int bit_depth = 0;  // 8 or 16 after expansion of palette / low-bit gray
};

// Decodes a PNG file to linear float in [0,1] using `tf` for colour channels.
// Palette and 1/2/4-bit gray files are expanded to 8 bit. Errors name the file.
Result<ImageF> read_png(const std::filesystem::path& path, TransferFunction tf,
                        PngInfo* info = nullptr);
// Same, from bytes in memory (e.g. a PNG embedded in a glTF); `name` is used
// in error messages.
Result<ImageF> read_png_memory(const uint8_t* bytes, size_t size, TransferFunction tf,
                               const std::string& name, PngInfo* info = nullptr);

// Encodes linear float to 8- or 16-bit codes with `tf`, clamping to [0,1]
// (NaN is refused as InvalidData), written atomically.
Status write_png(const ImageF& image, const std::filesystem::path& path, int bit_depth,
                 TransferFunction tf);
// The same encoding into memory (e.g. to embed in a glTF); `name` is used in
// error messages.
Result<std::string> encode_png(const ImageF& image, int bit_depth, TransferFunction tf,
                               const std::string& name);

}  // namespace wtex
