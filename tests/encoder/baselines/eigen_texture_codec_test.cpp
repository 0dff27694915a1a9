// The component stream of the eigen-texture section: packing round-trips,
// and a damaged or inconsistent stream is refused with a message instead of
// being read past its end.
#include <gtest/gtest.h>

#include "common/baselines/eigen_texture_codec.h"
#include "common/container/eigen_texture_section.h"

namespace wb = wtex::baselines;

namespace {

std::vector<wb::EigenFace> sample_faces(uint32_t views, uint32_t values) {
  std::vector<wb::EigenFace> faces(3);
  for (uint32_t k = 0; k < 2; ++k) {
    wb::EigenComponent c;
    c.scale_code = 40 - static_cast<int32_t>(k) * 50;  // one negative code
    for (uint32_t g = 0; g < views; ++g) c.coefficients.push_back(static_cast<int32_t>(g * 7) - 20);
    for (uint32_t j = 0; j < values; ++j) c.basis.push_back(j % 5 == 0 ? 100000 * static_cast<int32_t>(k + 1) : -static_cast<int32_t>(j % 3));
    faces[k == 0 ? 0 : 2].push_back(c);
  }
  return faces;
}

}  // namespace

TEST(EigenTextureCodec, UsedTexelOrderCoversTheTriangleHalf) {
  const auto order = wb::used_texel_order(4);
  ASSERT_EQ(order.size(), 10u);  // m(m+1)/2
  for (uint32_t t : order) EXPECT_LE(t % 4 + t / 4, 3u);
  EXPECT_EQ(order.front(), 0u);
  EXPECT_EQ(order.back(), 12u);  // (x, y) = (0, 3)
}

TEST(EigenTextureCodec, StreamRoundTrips) {
  const auto faces = sample_faces(6, 30);
  auto raw = wb::pack_eigen_stream(faces, 6, 30);
  ASSERT_TRUE(raw.ok());
  auto back = wb::unpack_eigen_stream(raw.value(), 3, 6, 30, 2, "s");
  ASSERT_TRUE(back.ok()) << back.error().message();
  ASSERT_EQ(back->size(), 3u);
  EXPECT_EQ((*back)[0].size(), 1u);
  EXPECT_EQ((*back)[1].size(), 0u);
  ASSERT_EQ((*back)[2].size(), 1u);
  EXPECT_EQ((*back)[2][0].scale_code, faces[2][0].scale_code);
  EXPECT_EQ((*back)[2][0].basis, faces[2][0].basis);
  EXPECT_EQ((*back)[0][0].coefficients, faces[0][0].coefficients);
  EXPECT_FLOAT_EQ(wb::eigen_basis_step(16), 0.5f);
}

TEST(EigenTextureCodec, RefusesDamagedStreams) {
  const auto faces = sample_faces(6, 30);
  const std::vector<uint8_t> raw = wb::pack_eigen_stream(faces, 6, 30).value();
  // Wrong declared total.
  EXPECT_EQ(wb::unpack_eigen_stream(raw, 3, 6, 30, 3, "s").error().code(), wtex::ErrorCode::InvalidData);
  // Cut at every length: refused, never read past the end.
  for (size_t n = 0; n < raw.size(); n += 7) {
    std::vector<uint8_t> cut(raw.begin(), raw.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_FALSE(wb::unpack_eigen_stream(cut, 3, 6, 30, 2, "s").ok()) << n;
  }
  // Trailing bytes.
  std::vector<uint8_t> longer = raw;
  longer.push_back(0);
  EXPECT_FALSE(wb::unpack_eigen_stream(longer, 3, 6, 30, 2, "s").ok());
  // A face claiming more eigen-vectors than views.
  std::vector<uint8_t> many = raw;
  many[0] = 7;
  auto r = wb::unpack_eigen_stream(many, 3, 6, 30, 2, "faces.wtex");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("faces.wtex"), std::string::npos);
  // Mismatched component arrays are refused when packing.
  auto bad = faces;
  bad[0][0].basis.pop_back();
  EXPECT_FALSE(wb::pack_eigen_stream(bad, 6, 30).ok());
}

TEST(EigenTextureSection, RoundTripsAndChecksBounds) {
  namespace wc = wtex::container;
  wc::EigenTextureParams p;
  p.face_count = 3;
  p.patch_size = 4;
  p.views = 6;
  p.component_count = 2;
  p.step = 0.01f;
  p.mean_format = 1;
  p.mean_width = 8;
  p.mean_height = 8;
  p.mean = {9, 8, 7};
  p.stream_raw_bytes = 500;
  p.stream = {1, 2, 3, 4};
  auto bytes = wc::serialize_eigen_texture(p);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  auto back = wc::parse_eigen_texture(bytes.value(), "s");
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back.value(), p);
  std::vector<uint8_t> cut(bytes->begin(), bytes->end() - 2);
  EXPECT_EQ(wc::parse_eigen_texture(cut, "s").error().code(), wtex::ErrorCode::OutOfBounds);
  p.step = -1;
  EXPECT_FALSE(wc::serialize_eigen_texture(p).ok());
}
