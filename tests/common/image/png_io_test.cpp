#include "common/image/png_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "common/image/image_io.h"
#include "common/image/srgb.h"
#include "tests/common/image/scratch_dir.h"

namespace fs = std::filesystem;

namespace {

wtex::ImageF gradient(int w, int h, int c) {
  wtex::ImageF img(w, h, c);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k)
        img.at(x, y, k) = static_cast<float>((x * 7 + y * 13 + k * 31) % 1000) / 999.0f;
  return img;
}

class PngRoundTrip : public ::testing::TestWithParam<std::tuple<int, int, wtex::TransferFunction>> {};

TEST_P(PngRoundTrip, WithinHalfACodeInTheEncodedDomain) {
  const auto [bits, channels, tf] = GetParam();
  const fs::path dir = wtex_test::scratch_dir();
  const wtex::ImageF img = gradient(41, 17, channels);
  const fs::path path = dir / "rt.png";
  ASSERT_TRUE(wtex::write_png(img, path, bits, tf).ok());
  wtex::PngInfo info;
  auto back = wtex::read_png(path, tf, &info);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(info.bit_depth, bits);
  EXPECT_EQ(info.channels, channels);
  ASSERT_EQ(back->width, 41);
  ASSERT_EQ(back->height, 17);
  ASSERT_EQ(back->channels, channels);
  const double half_code = 0.5 / (bits == 16 ? 65535.0 : 255.0);
  const bool has_alpha = channels == 2 || channels == 4;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int k = 0; k < channels; ++k) {
        const bool alpha = has_alpha && k == channels - 1;
        const bool srgb = tf == wtex::TransferFunction::Srgb && !alpha;
        // Quantisation happens on the encoded value: compare there.
        const double want = srgb ? wtex::linear_to_srgb(img.at(x, y, k)) : img.at(x, y, k);
        const double got = srgb ? wtex::linear_to_srgb(back->at(x, y, k)) : back->at(x, y, k);
        ASSERT_NEAR(got, want, half_code + 1e-6) << x << "," << y << "," << k;
      }
}

INSTANTIATE_TEST_SUITE_P(
    BitsChannelsTransfer, PngRoundTrip,
    ::testing::Combine(::testing::Values(8, 16), ::testing::Values(1, 2, 3, 4),
                       ::testing::Values(wtex::TransferFunction::Linear, wtex::TransferFunction::Srgb)));

TEST(Png, SrgbDecodeOfKnownCodes) {
  const fs::path dir = wtex_test::scratch_dir();
  // Encode codes 0, 188, 255 exactly by writing linear values that map to them.
  wtex::ImageF img(3, 1, 1);
  img.data = {0.0f, 188.0f / 255.0f, 1.0f};
  ASSERT_TRUE(wtex::write_png(img, dir / "codes.png", 8, wtex::TransferFunction::Linear).ok());
  auto dec = wtex::read_png(dir / "codes.png", wtex::TransferFunction::Srgb);
  ASSERT_TRUE(dec.ok()) << dec.error().message();
  EXPECT_EQ(dec->data[0], 0.0f);
  EXPECT_NEAR(dec->data[1], std::pow((188.0 / 255.0 + 0.055) / 1.055, 2.4), 1e-6);
  EXPECT_NEAR(dec->data[1], 0.5029, 1e-4);
  EXPECT_EQ(dec->data[2], 1.0f);
  auto lin = wtex::read_png(dir / "codes.png", wtex::TransferFunction::Linear);
  ASSERT_TRUE(lin.ok());
  EXPECT_NEAR(lin->data[1], 188.0 / 255.0, 1e-7);
}

TEST(Png, WriterClampsOutOfRangeValues) {
  const fs::path dir = wtex_test::scratch_dir();
  wtex::ImageF img(2, 1, 1);
  img.data = {-0.5f, 3.0f};
  ASSERT_TRUE(wtex::write_png(img, dir / "clamp.png", 16, wtex::TransferFunction::Linear).ok());
  auto back = wtex::read_png(dir / "clamp.png", wtex::TransferFunction::Linear);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->data[0], 0.0f);
  EXPECT_EQ(back->data[1], 1.0f);
}

TEST(Png, WriterRefusesNaNAndBadBitDepthLeavingNoFile) {
  const fs::path dir = wtex_test::scratch_dir();
  wtex::ImageF img(2, 2, 3, 0.5f);
  EXPECT_FALSE(wtex::write_png(img, dir / "a.png", 12, wtex::TransferFunction::Linear).ok());
  img.data[4] = std::numeric_limits<float>::quiet_NaN();
  auto st = wtex::write_png(img, dir / "b.png", 8, wtex::TransferFunction::Srgb);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), wtex::ErrorCode::InvalidData);
  EXPECT_EQ(wtex_test::entry_count(dir), 0u);
}

TEST(Png, NotAPngAndTruncatedPngGiveNamedErrors) {
  const fs::path dir = wtex_test::scratch_dir();
  { std::ofstream(dir / "text.png") << "hello, not a png"; }
  auto bad = wtex::read_png(dir / "text.png", wtex::TransferFunction::Srgb);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code(), wtex::ErrorCode::BadMagic);
  EXPECT_NE(bad.error().message().find("text.png"), std::string::npos);

  ASSERT_TRUE(wtex::write_png(gradient(64, 64, 3), dir / "full.png", 8, wtex::TransferFunction::Srgb).ok());
  std::ifstream in(dir / "full.png", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir / "cut.png", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  auto cut = wtex::read_png(dir / "cut.png", wtex::TransferFunction::Srgb);
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.error().message().find("cut.png"), std::string::npos) << cut.error().message();
}

TEST(Png, TransferFunctionNamesParse) {
  EXPECT_EQ(wtex::parse_transfer_function("srgb").value(), wtex::TransferFunction::Srgb);
  EXPECT_EQ(wtex::parse_transfer_function("linear").value(), wtex::TransferFunction::Linear);
  EXPECT_FALSE(wtex::parse_transfer_function("gamma22").ok());
  EXPECT_STREQ(wtex::transfer_function_name(wtex::TransferFunction::Srgb), "srgb");
}

TEST(ImageIo, DispatchesByExtensionAndRejectsOthers) {
  const fs::path dir = wtex_test::scratch_dir();
  const wtex::ImageF img = gradient(5, 4, 3);
  ASSERT_TRUE(wtex::write_image(img, dir / "a.EXR", 32, wtex::TransferFunction::Linear).ok());
  auto exr = wtex::read_image(dir / "a.EXR", wtex::TransferFunction::Srgb);  // tf ignored for EXR
  ASSERT_TRUE(exr.ok());
  EXPECT_EQ(exr->data, img.data);
  EXPECT_FALSE(wtex::write_image(img, dir / "b.exr", 8, wtex::TransferFunction::Linear).ok());
  EXPECT_FALSE(wtex::write_image(img, dir / "c.tif", 8, wtex::TransferFunction::Linear).ok());
  auto fmt = wtex::image_format_from_path("x.jpg");
  ASSERT_FALSE(fmt.ok());
  EXPECT_NE(fmt.error().message().find("x.jpg"), std::string::npos);
}

}  // namespace
