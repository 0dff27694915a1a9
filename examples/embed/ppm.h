// Writes a wavetex::Image's RGB as a binary PPM (8-bit sRGB), so the example
// needs no image library.
#pragma once

#include <string>

#include <wavetex/wavetex.h>

bool write_ppm(const wavetex::Image& image, const std::string& path);
