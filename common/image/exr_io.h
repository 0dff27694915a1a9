// Linear OpenEXR I/O in float32 through Imf::InputFile/OutputFile and
// FrameBuffer slices (never the half-precision Rgba interface).
#pragma once

#include <filesystem>

#include "common/core/result.h"
#include "common/image/image.h"

namespace wtex {

// Reads a scanline or tiled single-part EXR. Channels: Y -> 1, Y+A -> 2,
// R,G,B -> 3, R,G,B,A -> 4 (other layouts: Unsupported). HALF, FLOAT and UINT
// channels are converted to float. Errors name the file: dimensions above
// kMaxImageDimension (LimitExceeded, before allocating), NaN/Inf pixels
// (InvalidData, with the pixel), any OpenEXR exception (InvalidData / Io).
Result<ImageF> read_exr(const std::filesystem::path& path);

enum class ExrCompression {
  // Fastest to write and read. Noisy float data (every simulated or real
  // exposure) does not compress anyway: on a 640x480 noisy RGB frame ZIP
  // saves under 1% and takes ~15x longer to write.
  None,
  // Lossless deflate; worthwhile for smooth data (albedo maps, clean renders).
  Zip,
};

// Writes FLOAT channels (1: Y, 2: Y,A, 3: R,G,B, 4: R,G,B,A) atomically
// (temp file + rename; no partial file on failure). Refuses NaN/Inf pixels
// (InvalidData) so that every file we write reads back.
Status write_exr(const ImageF& image, const std::filesystem::path& path,
                 ExrCompression compression = ExrCompression::Zip);

}  // namespace wtex
