// Fuzz target: the PNG reader (common/image/png_io.h) from memory, behind the
// project's caps (kMaxImageDimension per side, kMaxImagePixels, the deflate
// bound on decoded bytes per file byte). Both transfer functions; an
// accepted image is finite, inside [0, 1] and of the shape it reports.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "common/image/png_io.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  for (auto tf : {wtex::TransferFunction::Srgb, wtex::TransferFunction::Linear}) {
    wtex::PngInfo info;
    auto image = wtex::read_png_memory(data, size, tf, "fuzz.png", &info);
    if (!image.ok()) {
      wtex_fuzz::require_names(image.error().message(), "fuzz.png");
      return 0;  // the second transfer function would refuse it the same way
    }
    wtex_fuzz::require(image->width == info.width && image->height == info.height &&
                           image->channels == info.channels,
                       "PngInfo differs from the image");
    wtex_fuzz::require(image->data.size() == image->pixel_count() * static_cast<size_t>(image->channels),
                       "pixel buffer size differs from the shape");
    for (float v : image->data) wtex_fuzz::require(v >= 0.0f && v <= 1.0f, "decoded value outside [0, 1]");
  }
  return 0;
}
