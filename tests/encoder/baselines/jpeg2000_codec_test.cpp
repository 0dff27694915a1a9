// The OpenJPEG wrapper of the jpeg2000 baseline: it meets its byte cap, its
// in-memory decode gives exactly what OpenJPEG's own file-stream decoder
// gives for the same codestream, the error falls as the cap grows, and bad
// codestreams are refused.
#include <gtest/gtest.h>
#include <openjpeg.h>

#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "common/baselines/jpeg2000_codec.h"
#include "common/container/jpeg2000_section.h"

namespace wb = wtex::baselines;

namespace {

// A smooth colour image with a few edges, 12-bit samples (like a texel atlas
// of 16×16 patches).
wb::J2kImage test_image(uint32_t w, uint32_t h) {
  wb::J2kImage img;
  img.width = w;
  img.height = h;
  img.precision = 12;
  img.samples.resize(3ull * w * h);
  for (uint32_t c = 0; c < 3; ++c)
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x) {
        double v = 0.5 + 0.3 * std::sin(0.05 * x * (c + 1)) * std::cos(0.07 * y) + (((x / 16) + (y / 16)) % 3) * 0.05;
        img.samples[(c * h + y) * w + x] = static_cast<uint16_t>(std::lround(std::clamp(v, 0.0, 1.0) * 4095));
      }
  return img;
}

double psnr_12bit(const wb::J2kImage& a, const wb::J2kImage& b) {
  double e = 0;
  for (size_t i = 0; i < a.samples.size(); ++i) {
    const double d = static_cast<double>(a.samples[i]) - b.samples[i];
    e += d * d;
  }
  const double mse = e / static_cast<double>(a.samples.size());
  return mse > 0 ? 10 * std::log10(4095.0 * 4095.0 / mse) : INFINITY;
}

// OpenJPEG's own decode of a .j2k file, through its file stream: an
// independent path from decode_j2k's memory stream and sample conversion.
std::vector<int32_t> reference_decode(const std::vector<uint8_t>& cs) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("wtex_j2k_ref_" + std::to_string(::getpid()) + ".j2k");
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(cs.data()), static_cast<std::streamsize>(cs.size()));
  opj_stream_t* stream = opj_stream_create_default_file_stream(file.c_str(), OPJ_TRUE);
  opj_codec_t* codec = opj_create_decompress(OPJ_CODEC_J2K);
  opj_dparameters_t p;
  opj_set_default_decoder_parameters(&p);
  std::vector<int32_t> out;
  opj_image_t* image = nullptr;
  if (stream && codec && opj_setup_decoder(codec, &p) && opj_read_header(stream, codec, &image) &&
      opj_decode(codec, stream, image) && opj_end_decompress(codec, stream))
    for (uint32_t c = 0; c < image->numcomps; ++c)
      out.insert(out.end(), image->comps[c].data, image->comps[c].data + image->comps[c].w * image->comps[c].h);
  if (image) opj_image_destroy(image);
  if (codec) opj_destroy_codec(codec);
  if (stream) opj_stream_destroy(stream);
  std::filesystem::remove(file);
  return out;
}

}  // namespace

TEST(Jpeg2000Codec, DecodeEqualsOpenJpegsOwnFileDecode) {
  const wb::J2kImage img = test_image(160, 96);
  wb::J2kEncodeOptions o;
  o.max_bytes = 4000;
  auto cs = wb::encode_j2k(img, o);
  ASSERT_TRUE(cs.ok()) << cs.error().message();
  auto dec = wb::decode_j2k(cs.value(), 160, 96, 12, "test");
  ASSERT_TRUE(dec.ok()) << dec.error().message();
  const std::vector<int32_t> ref = reference_decode(cs.value());
  ASSERT_EQ(ref.size(), dec->samples.size());
  size_t differing = 0;
  for (size_t i = 0; i < ref.size(); ++i) differing += std::clamp(ref[i], 0, 4095) != dec->samples[i];
  EXPECT_EQ(differing, 0u);
  // Lossy, not garbage: the decode is close to the input, not equal to it.
  const double p = psnr_12bit(img, dec.value());
  EXPECT_GT(p, 30.0);
  EXPECT_LT(p, 80.0);
}

TEST(Jpeg2000Codec, MeetsTheByteCapAndErrorFallsWithBytes) {
  const wb::J2kImage img = test_image(256, 256);
  const double raw = 256.0 * 256 * 3 * 12 / 8;
  double last_psnr = 0;
  for (double ratio : {80.0, 40.0, 20.0, 10.0}) {
    wb::J2kEncodeOptions o;
    o.max_bytes = static_cast<uint64_t>(raw / ratio);
    auto cs = wb::encode_j2k(img, o);
    ASSERT_TRUE(cs.ok()) << cs.error().message();
    // OpenJPEG's cap holds to within its marker bytes (a few tens of bytes).
    EXPECT_LE(static_cast<double>(cs->size()), 1.01 * static_cast<double>(o.max_bytes)) << ratio;
    EXPECT_GT(cs->size(), 0.8 * static_cast<double>(o.max_bytes)) << ratio;
    auto dec = wb::decode_j2k(cs.value(), 256, 256, 12, "test");
    ASSERT_TRUE(dec.ok());
    const double p = psnr_12bit(img, dec.value());
    EXPECT_GT(p, last_psnr + 1.0) << "ratio " << ratio;
    std::printf("ratio %g:1 -> %zu bytes, %.2f dB (12-bit)\n", ratio, cs->size(), p);
    last_psnr = p;
  }
}

TEST(Jpeg2000Codec, RefusesBadInput) {
  wb::J2kImage bad;
  bad.width = 10;
  bad.height = 10;
  bad.samples.resize(10);  // not 3 × 100
  EXPECT_EQ(wb::encode_j2k(bad, {}).error().code(), wtex::ErrorCode::InvalidArgument);
  const std::vector<uint8_t> junk(200, 0x5A);
  auto d = wb::decode_j2k(junk, 10, 10, 12, "junk.j2k");
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message().find("junk.j2k"), std::string::npos);
  // A real codestream of another size is refused, not read out of bounds.
  auto cs = wb::encode_j2k(test_image(64, 32), {});
  ASSERT_TRUE(cs.ok());
  EXPECT_EQ(wb::decode_j2k(cs.value(), 32, 64, 12, "t").error().code(), wtex::ErrorCode::InvalidData);
  // Cut short: refused or decoded, never a crash; the cut keeps the main header.
  std::vector<uint8_t> cut(cs->begin(), cs->begin() + static_cast<std::ptrdiff_t>(cs->size() / 3));
  (void)wb::decode_j2k(cut, 64, 32, 12, "cut");
}

TEST(Jpeg2000Section, RoundTripsAndRefusesDamage) {
  namespace wc = wtex::container;
  wc::Jpeg2000Params p;
  p.width = 64;
  p.height = 32;
  p.precision = 12;
  p.scale = 1.0f / 4095;
  p.codestreams = {{1, 2, 3}, {4, 5, 6, 7, 8}};
  auto bytes = wc::serialize_jpeg2000(p);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  auto back = wc::parse_jpeg2000(bytes.value(), "s");
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back.value(), p);
  // A stream entry pointing past the payload.
  std::vector<uint8_t> damaged = bytes.value();
  const uint64_t table = 64;
  uint64_t huge = 1ull << 40;
  std::memcpy(damaged.data() + table + 8, &huge, 8);
  EXPECT_EQ(wc::parse_jpeg2000(damaged, "s").error().code(), wtex::ErrorCode::OutOfBounds);
  // Precision 0 is refused.
  damaged = bytes.value();
  damaged[20] = 0;
  EXPECT_EQ(wc::parse_jpeg2000(damaged, "s").error().code(), wtex::ErrorCode::InvalidData);
  p.codestreams[1].clear();
  EXPECT_FALSE(wc::serialize_jpeg2000(p).ok());
}
