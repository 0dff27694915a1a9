// The lossy albedo coder of compact storage: error bounded by the step,
// finer steps cost more bytes, damaged blobs give named errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "common/container/limits.h"
#include "common/decode/albedo_codec.h"
#include "common/decode/decoded_parameters.h"

namespace {

namespace wd = wtex::decode;
using wtex::ErrorCode;

// A smooth gradient plus a checker edge: both smooth and sharp content.
std::vector<float> test_atlas(uint32_t w, uint32_t h) {
  std::vector<float> rgb(size_t{w} * h * 3);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x)
      for (uint32_t c = 0; c < 3; ++c)
        rgb[(size_t{y} * w + x) * 3 + c] = 0.2f + 0.5f * static_cast<float>(x) / w * (c + 1) / 3.0f +
                                          (((x / 5) + (y / 7)) % 2 ? 0.15f : 0.0f);
  return rgb;
}

double rms_error(const std::vector<float>& a, const std::vector<float>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
  return std::sqrt(s / static_cast<double>(a.size()));  // a is never empty here
}

TEST(AlbedoCodec, RoundTripErrorIsBoundedByTheStep) {
  const uint32_t w = 64, h = 48;
  const std::vector<float> rgb = test_atlas(w, h);
  size_t previous_bytes = 0;
  for (float step : {0.1f, 0.02f, 0.004f}) {
    wd::AlbedoCodingOptions o;
    o.tile = 16;
    o.step = step;
    auto coded = wd::encode_albedo(rgb, w, h, o);
    ASSERT_TRUE(coded.ok()) << coded.error().message();
    EXPECT_EQ(coded->codec, wtex::container::DiffuseCodec::Coded);
    EXPECT_EQ(coded->coded_format, wd::kAlbedoFormatDb2Tiles);
    auto decoded = wd::decode_coded_albedo(*coded, "t");
    ASSERT_TRUE(decoded.ok()) << decoded.error().message();
    ASSERT_EQ(decoded->size(), rgb.size());
    // Orthonormal transforms: RMS error <= step/2 (uniform rounding per coefficient).
    const double e = rms_error(rgb, *decoded);
    EXPECT_LE(e, step / 2.0) << "step " << step;
    EXPECT_GT(e, 0.0) << "a lossy coder that loses nothing is suspicious at step " << step;
    // Finer steps cost more bytes.
    EXPECT_GT(coded->coded.size(), previous_bytes);
    previous_bytes = coded->coded.size();
    // decode_albedo (what wtex-eval and the runtime call) returns the same.
    auto atlas = wd::decode_albedo(*coded);
    ASSERT_TRUE(atlas.ok()) << atlas.error().message();
    EXPECT_EQ(atlas->rgb, *decoded);
  }
}

TEST(AlbedoCodec, RefusesAtlasNotMadeOfTiles) {
  wd::AlbedoCodingOptions o;
  o.tile = 16;
  auto coded = wd::encode_albedo(test_atlas(40, 32), 40, 32, o);
  ASSERT_FALSE(coded.ok());
  EXPECT_EQ(coded.error().code(), ErrorCode::InvalidArgument);
}

wtex::container::DiffuseParams valid_blob() {
  wd::AlbedoCodingOptions o;
  o.tile = 16;
  o.step = 0.01f;
  auto coded = wd::encode_albedo(test_atlas(32, 32), 32, 32, o);
  EXPECT_TRUE(coded.ok());
  return *coded;
}

TEST(AlbedoCodec, TruncatedBlobIsNamed) {
  auto d = valid_blob();
  d.coded.resize(d.coded.size() - 5);
  auto r = wd::decode_coded_albedo(d, "cut.wtex diffuse");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::Truncated);
  EXPECT_NE(r.error().message().find("cut.wtex diffuse"), std::string::npos);
}

TEST(AlbedoCodec, DeclaredSizeAboveCapIsRefused) {
  auto d = valid_blob();
  wd::CodedAlbedoHeader h;
  std::memcpy(&h, d.coded.data(), sizeof h);
  h.raw_bytes = wtex::container::limits::kMaxCodedAlbedoRawBytes + 1;
  std::memcpy(d.coded.data(), &h, sizeof h);
  auto r = wd::decode_coded_albedo(d, "big");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::LimitExceeded);
}

TEST(AlbedoCodec, BadStepAndUnknownFormatAreRefused) {
  auto d = valid_blob();
  wd::CodedAlbedoHeader h;
  std::memcpy(&h, d.coded.data(), sizeof h);
  h.step = -1.0f;
  std::memcpy(d.coded.data(), &h, sizeof h);
  auto r = wd::decode_coded_albedo(d, "step");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::InvalidData);
  auto e = valid_blob();
  e.coded_format = 99;
  auto u = wd::decode_albedo(e);
  ASSERT_FALSE(u.ok());
  EXPECT_EQ(u.error().code(), ErrorCode::Unsupported);
}

}  // namespace
