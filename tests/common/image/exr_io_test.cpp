#include "common/image/exr_io.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "tests/common/image/scratch_dir.h"

namespace fs = std::filesystem;

namespace {

wtex::ImageF ramp(int w, int h, int c) {
  wtex::ImageF img(w, h, c);
  for (size_t i = 0; i < img.data.size(); ++i)
    // Values that are not representable in half, so a half path would show.
    img.data[i] = static_cast<float>(i) * 0.001234567f - 3.0f + 1e-7f * static_cast<float>(i % 7);
  return img;
}

// Writes one FLOAT or HALF channel set straight through OpenEXR, bypassing
// write_exr's checks, to craft inputs the reader must handle or reject.
void write_raw_exr(const fs::path& path, int w, int h, const std::vector<const char*>& names,
                   const std::vector<float>& interleaved, Imf::PixelType type) {
  Imf::Header header(w, h);
  for (const char* n : names) header.channels().insert(n, Imf::Channel(type));
  const size_t c = names.size();
  std::vector<half> halves(interleaved.begin(), interleaved.end());
  Imf::FrameBuffer fb;
  for (size_t k = 0; k < c; ++k) {
    char* base = type == Imf::HALF ? reinterpret_cast<char*>(halves.data() + k)
                                   : const_cast<char*>(reinterpret_cast<const char*>(interleaved.data() + k));
    const size_t elem = type == Imf::HALF ? sizeof(half) : sizeof(float);
    fb.insert(names[k], Imf::Slice(type, base, elem * c, elem * c * static_cast<size_t>(w)));
  }
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(fb);
  out.writePixels(h);
}

TEST(Exr, FloatRoundTripIsBitExactForEveryChannelCount) {
  const fs::path dir = wtex_test::scratch_dir();
  for (int c = 1; c <= 4; ++c) {
    const wtex::ImageF img = ramp(37, 23, c);
    const fs::path path = dir / ("rt" + std::to_string(c) + ".exr");
    ASSERT_TRUE(wtex::write_exr(img, path).ok());
    auto back = wtex::read_exr(path);
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(back->width, 37);
    EXPECT_EQ(back->height, 23);
    EXPECT_EQ(back->channels, c);
    ASSERT_EQ(back->data.size(), img.data.size());
    EXPECT_EQ(std::memcmp(back->data.data(), img.data.data(), img.data.size() * sizeof(float)), 0)
        << "channels " << c;
  }
  // Only the finished files: no temporaries left behind.
  EXPECT_EQ(wtex_test::entry_count(dir), 4u);
}

TEST(Exr, UncompressedRoundTripIsBitExactToo) {
  const fs::path dir = wtex_test::scratch_dir();
  const wtex::ImageF img = ramp(19, 11, 3);
  ASSERT_TRUE(wtex::write_exr(img, dir / "raw.exr", wtex::ExrCompression::None).ok());
  auto back = wtex::read_exr(dir / "raw.exr");
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(std::memcmp(back->data.data(), img.data.data(), img.data.size() * sizeof(float)), 0);
  // Uncompressed: header plus exactly the float payload (plus offsets).
  EXPECT_GT(fs::file_size(dir / "raw.exr"), img.data.size() * sizeof(float));
}

TEST(Exr, ReadsHalfChannelsAsFloat) {
  const fs::path dir = wtex_test::scratch_dir();
  const std::vector<float> px = {0.5f, 0.25f, 2.0f, 1.0f, -1.5f, 8.0f};
  write_raw_exr(dir / "half.exr", 2, 1, {"R", "G", "B"}, px, Imf::HALF);
  auto img = wtex::read_exr(dir / "half.exr");
  ASSERT_TRUE(img.ok()) << img.error().message();
  ASSERT_EQ(img->channels, 3);
  for (size_t i = 0; i < px.size(); ++i) EXPECT_EQ(img->data[i], px[i]);  // all exact in half
}

TEST(Exr, NaNPixelIsRejectedNamingFileAndPixel) {
  const fs::path dir = wtex_test::scratch_dir();
  std::vector<float> px(4 * 3 * 3, 0.5f);
  px[(2 * 4 + 3) * 3 + 1] = std::numeric_limits<float>::quiet_NaN();  // pixel (3, 2), G
  write_raw_exr(dir / "nan.exr", 4, 3, {"R", "G", "B"}, px, Imf::FLOAT);
  auto img = wtex::read_exr(dir / "nan.exr");
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().code(), wtex::ErrorCode::InvalidData);
  EXPECT_NE(img.error().message().find("nan.exr"), std::string::npos) << img.error().message();
  EXPECT_NE(img.error().message().find("(3, 2)"), std::string::npos) << img.error().message();
}

TEST(Exr, InfinitePixelIsRejected) {
  const fs::path dir = wtex_test::scratch_dir();
  std::vector<float> px(2, 1.0f);
  px[1] = std::numeric_limits<float>::infinity();
  write_raw_exr(dir / "inf.exr", 2, 1, {"Y"}, px, Imf::FLOAT);
  auto img = wtex::read_exr(dir / "inf.exr");
  ASSERT_FALSE(img.ok());
  EXPECT_NE(img.error().message().find("infinite"), std::string::npos);
}

TEST(Exr, WriterRefusesNaNAndLeavesNoFile) {
  const fs::path dir = wtex_test::scratch_dir();
  wtex::ImageF img(3, 3, 3, 0.25f);
  img.at(1, 1, 0) = std::numeric_limits<float>::quiet_NaN();
  auto st = wtex::write_exr(img, dir / "bad.exr");
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(wtex_test::entry_count(dir), 0u);
}

TEST(Exr, OversizedDataWindowIsRefusedBeforeAllocating) {
  const fs::path dir = wtex_test::scratch_dir();
  const int w = wtex::kMaxImageDimension + 1;
  std::vector<float> px(static_cast<size_t>(w), 0.0f);
  write_raw_exr(dir / "wide.exr", w, 1, {"Y"}, px, Imf::FLOAT);
  auto img = wtex::read_exr(dir / "wide.exr");
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().code(), wtex::ErrorCode::LimitExceeded);
  EXPECT_NE(img.error().message().find("wide.exr"), std::string::npos);
}

TEST(Exr, GarbageAndMissingFilesGiveNamedErrors) {
  const fs::path dir = wtex_test::scratch_dir();
  { std::ofstream(dir / "junk.exr") << "this is not an OpenEXR file at all"; }
  auto junk = wtex::read_exr(dir / "junk.exr");
  ASSERT_FALSE(junk.ok());
  EXPECT_NE(junk.error().message().find("junk.exr"), std::string::npos);
  auto missing = wtex::read_exr(dir / "missing.exr");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code(), wtex::ErrorCode::NotFound);
  EXPECT_NE(missing.error().message().find("missing.exr"), std::string::npos);
}

TEST(Exr, TruncatedFileIsAnErrorNotACrash) {
  const fs::path dir = wtex_test::scratch_dir();
  ASSERT_TRUE(wtex::write_exr(ramp(64, 64, 3), dir / "full.exr").ok());
  std::ifstream in(dir / "full.exr", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir / "cut.exr", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  auto img = wtex::read_exr(dir / "cut.exr");
  ASSERT_FALSE(img.ok());
  EXPECT_NE(img.error().message().find("cut.exr"), std::string::npos);
}

TEST(Exr, UnsupportedChannelLayoutIsNamed) {
  const fs::path dir = wtex_test::scratch_dir();
  std::vector<float> px(4, 0.5f);
  write_raw_exr(dir / "z.exr", 2, 1, {"U", "V"}, px, Imf::FLOAT);
  auto img = wtex::read_exr(dir / "z.exr");
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().code(), wtex::ErrorCode::Unsupported);
  EXPECT_NE(img.error().message().find("U,V"), std::string::npos) << img.error().message();
}

}  // namespace
