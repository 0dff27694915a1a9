// Fuzz target: the EXR reader (common/image/exr_io.h) through OpenEXR, behind
// the project's caps (dimensions, pixel count, decoded bytes per file byte,
// checked before the pixels are allocated). An accepted image is finite and
// of a supported shape. OpenEXR itself is Debian's uninstrumented build, so
// coverage guidance stops at its API; ASan still checks our side.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "common/image/exr_io.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static wtex_fuzz::MemoryFile file("fuzz.exr");
  const auto& path = file.set(data, size);
  auto image = wtex::read_exr(path);
  if (!image.ok()) {
    wtex_fuzz::require_names(image.error().message(), path.string());
    return 0;
  }
  wtex_fuzz::require(image->width > 0 && image->height > 0 && image->width <= wtex::kMaxImageDimension &&
                         image->height <= wtex::kMaxImageDimension,
                     "accepted image outside the dimension cap");
  wtex_fuzz::require(image->data.size() == image->pixel_count() * static_cast<size_t>(image->channels),
                     "pixel buffer size differs from the shape");
  for (float v : image->data) wtex_fuzz::require(std::isfinite(v), "accepted a NaN or infinite pixel");
  return 0;
}
