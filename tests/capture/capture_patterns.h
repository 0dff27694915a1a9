// Synthetic raw frames with known colours, shared by the fixture generator
// (make_capture_fixtures.cpp, which writes tests/data/capture/) and the
// tests that check them. Nothing here uses the code under test: YUYV bytes
// are packed by hand from published code values, and MJPG frames are
// encoded by libjpeg-turbo from known R'G'B' blocks.
#pragma once

#include <turbojpeg.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace capture_test {

struct Ycc {
  uint8_t y, cb, cr;
};
struct Rgb {
  double r, g, b;  // gamma-encoded R'G'B' in [0, 1]
};

// 75% colour bars, 8-bit limited range, BT.601 (ITU-R BT.801 test pattern
// values): white, yellow, cyan, green, magenta, red, blue, black.
inline const std::array<Ycc, 8> kBars601 = {{{180, 128, 128}, {162, 44, 142}, {131, 156, 44}, {112, 72, 58},
                                             {84, 184, 198}, {65, 100, 212}, {35, 212, 114}, {16, 128, 128}}};
// The same bars encoded with the BT.709 matrix (8-bit limited range).
inline const std::array<Ycc, 8> kBars709 = {{{180, 128, 128}, {168, 44, 136}, {145, 147, 44}, {133, 63, 52},
                                             {63, 193, 204}, {51, 109, 212}, {28, 212, 120}, {16, 128, 128}}};
// What both tables encode: R'G'B' of each bar.
inline const std::array<Rgb, 8> kBarsRgb = {{{0.75, 0.75, 0.75}, {0.75, 0.75, 0}, {0, 0.75, 0.75}, {0, 0.75, 0},
                                             {0.75, 0, 0.75}, {0.75, 0, 0}, {0, 0, 0.75}, {0, 0, 0}}};

// Frame geometry of the fixtures: 64x48, bars 8 pixels wide, rows padded to
// 160 bytes (128 bytes of pixels + 32 bytes a driver might add) so that a
// decoder ignoring bytesperline reads garbage.
inline constexpr int kWidth = 64;
inline constexpr int kHeight = 48;
inline constexpr int kStride = 160;
inline constexpr uint8_t kPadByte = 0xEE;

// YUYV frame of vertical bars (bar = x / 8), every luma code offset by
// `dy` (clamped to 1..254), padding bytes set to kPadByte.
inline std::vector<uint8_t> yuyv_bars(const std::array<Ycc, 8>& bars, int dy, int stride = kStride) {
  std::vector<uint8_t> f(static_cast<size_t>(stride) * kHeight, kPadByte);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; x += 2) {
      const Ycc& c = bars[static_cast<size_t>(x / 8)];
      const int yy = std::min(254, std::max(1, c.y + dy));
      uint8_t* p = f.data() + static_cast<size_t>(y) * stride + static_cast<size_t>(x) * 2;
      p[0] = static_cast<uint8_t>(yy);
      p[1] = c.cb;
      p[2] = static_cast<uint8_t>(yy);
      p[3] = c.cr;
    }
  return f;
}

// A flat YUYV frame (the dark frame).
inline std::vector<uint8_t> yuyv_flat(Ycc c, int stride = kStride) {
  std::array<Ycc, 8> bars;
  bars.fill(c);
  return yuyv_bars(bars, 0, stride);
}

// 12 blocks of 16x16 (4 across, 3 down) of known 8-bit R'G'B' colours.
inline const std::array<std::array<uint8_t, 3>, 12> kBlocks = {{{255, 255, 255}, {200, 40, 40},  {40, 200, 40},
                                                                {40, 40, 200},   {230, 200, 60}, {60, 200, 230},
                                                                {200, 60, 230},  {128, 128, 128}, {20, 20, 20},
                                                                {250, 128, 10},  {90, 60, 30},   {0, 0, 0}}};

// The block colours scaled by `scale`, as packed RGB.
inline std::vector<uint8_t> rgb_blocks(double scale) {
  std::vector<uint8_t> rgb(static_cast<size_t>(kWidth) * kHeight * 3);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const auto& c = kBlocks[static_cast<size_t>((y / 16) * 4 + x / 16)];
      for (int k = 0; k < 3; ++k)
        rgb[(static_cast<size_t>(y) * kWidth + x) * 3 + k] = static_cast<uint8_t>(c[static_cast<size_t>(k)] * scale + 0.5);
    }
  return rgb;
}

// JPEG of a packed RGB image, as a UVC camera would send it (4:2:2).
inline std::vector<uint8_t> jpeg_from_rgb(const std::vector<uint8_t>& rgb, int subsamp = TJSAMP_422, int quality = 95) {
  tjhandle h = tjInitCompress();
  if (!h) throw std::runtime_error("tjInitCompress failed");
  unsigned char* out = nullptr;
  unsigned long size = 0;
  const int r = tjCompress2(h, rgb.data(), kWidth, 0, kHeight, TJPF_RGB, &out, &size, subsamp, quality,
                            TJFLAG_ACCURATEDCT);
  std::vector<uint8_t> bytes;
  if (r == 0) bytes.assign(out, out + size);
  tjFree(out);
  const std::string err = r == 0 ? "" : tjGetErrorStr2(h);
  tjDestroy(h);
  if (r != 0) throw std::runtime_error("tjCompress2 failed: " + err);
  return bytes;
}

// The JPEG without its DHT segments, as many UVC cameras send MJPG (the
// decoder must fall back to the standard Huffman tables).
inline std::vector<uint8_t> strip_dht(const std::vector<uint8_t>& jpeg) {
  std::vector<uint8_t> out(jpeg.begin(), jpeg.begin() + 2);  // SOI
  size_t i = 2;
  while (i + 4 <= jpeg.size() && jpeg[i] == 0xFF) {
    const uint8_t marker = jpeg[i + 1];
    const size_t len = (static_cast<size_t>(jpeg[i + 2]) << 8) | jpeg[i + 3];
    if (marker == 0xDA) break;  // SOS: entropy-coded data follows
    if (marker != 0xC4) out.insert(out.end(), jpeg.begin() + static_cast<long>(i), jpeg.begin() + static_cast<long>(i + 2 + len));
    i += 2 + len;
  }
  out.insert(out.end(), jpeg.begin() + static_cast<long>(i), jpeg.end());
  return out;
}

}  // namespace capture_test
