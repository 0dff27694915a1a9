// What the window's screenshot relies on (runtime/window/window_presenter.cpp):
// sRGB codes decoded with srgb_to_linear and written as an sRGB PNG come back
// as the same bytes, every one of the 256, and the file says it is sRGB (an
// sRGB chunk, no linear gAMA 1.0), as headless PNGs do.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "common/image/png_io.h"
#include "common/image/srgb.h"
#include "tests/common/image/scratch_dir.h"

namespace {

TEST(SrgbPng, EveryCodeSurvivesTheDecodeEncodeRoundTripAndTheFileIsMarkedSrgb) {
  wtex::ImageF img(256, 1, 3);
  for (int code = 0; code < 256; ++code)
    for (int c = 0; c < 3; ++c) img.at(code, 0, c) = wtex::srgb_to_linear(float(code) / 255.0f);
  const std::filesystem::path path = wtex_test::scratch_dir() / "codes.png";
  ASSERT_TRUE(wtex::write_png(img, path, 8, wtex::TransferFunction::Srgb).ok());
  // Read as linear: code / 255, the stored bytes themselves.
  auto back = wtex::read_png(path, wtex::TransferFunction::Linear);
  ASSERT_TRUE(back.ok()) << back.error().message();
  for (int code = 0; code < 256; ++code)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(int(back->at(code, 0, c) * 255.0f + 0.5f), code) << "code " << code;
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(bytes.find("sRGB"), std::string::npos);
  EXPECT_EQ(bytes.find("gAMA"), std::string::npos);
}

}  // namespace
