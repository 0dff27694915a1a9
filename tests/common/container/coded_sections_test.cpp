// Compact storage's coded atlas (payload major 3) and coded metadata
// (payload major 2): they round-trip to the same values, take a small
// fraction of the raw bytes, and the reader refuses a frame or a declared
// size that does not hold what the header says.
#include <gtest/gtest.h>

#include "common/container/container_reader.h"
#include "sample_container.h"

namespace wc = wtex::container;

namespace {

// A 4,212-face row-major atlas of 16 x 16 patches (fish's), some faces flagged.
wc::AtlasLayout large_atlas() {
  wc::AtlasLayout a;
  a.patch_size = 16;
  a.width = a.height = 65 * 16;
  for (uint32_t f = 0; f < 4212; ++f) {
    a.origins.push_back({(f % 65) * 16, (f / 65) * 16});
    a.face_flags.push_back(f % 17 == 0 ? wc::kFaceUnobserved : 0u);
  }
  return a;
}

uint16_t payload_major(const std::vector<uint8_t>& file, wc::SectionType type) {
  return wtex_test::get<uint16_t>(file, wtex_test::record_offset(file, wtex_test::section_index(file, type)) + 4);
}

}  // namespace

TEST(CodedSections, AtlasAndMetadataRoundTripToTheSameValues) {
  for (wc::ContainerContents c : {wtex_test::make_sample_contents(), wtex_test::make_mixed_sample_contents()}) {
    c.atlas.coded = true;
    c.metadata.coded = true;
    const std::vector<uint8_t> file = wtex_test::build_bytes(c);
    EXPECT_EQ(payload_major(file, wc::SectionType::AtlasLayout), wc::kAtlasCodedPayloadMajor);
    EXPECT_EQ(payload_major(file, wc::SectionType::Metadata), wc::kMetadataCodedPayloadMajor);
    auto v = wc::parse_container(file, "coded.wtex");
    ASSERT_TRUE(v.ok()) << v.error().message();
    EXPECT_EQ(v->atlas, c.atlas);  // origins, flags, size classes, and coded
    EXPECT_EQ(v->metadata, c.metadata);
  }
}

TEST(CodedSections, TheCodedAtlasIsAFractionOfTheRawArrays) {
  wc::AtlasLayout a = large_atlas();
  const size_t raw = wc::serialize_atlas(a)->size();
  a.coded = true;
  const size_t coded = wc::serialize_atlas(a)->size();
  EXPECT_GT(raw, 4212u * 12);
  EXPECT_LT(coded * 50, raw) << coded << " coded against " << raw << " raw bytes";
  auto back = wc::parse_atlas(wc::serialize_atlas(a).value(), "atlas", wc::kAtlasCodedPayloadMajor);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back.value(), a);
}

TEST(CodedSections, ReaderRefusesABadFrameOrDeclaredSize) {
  wc::ContainerContents c = wtex_test::make_sample_contents();
  c.atlas.coded = true;
  c.metadata.coded = true;
  // Atlas header: origins_offset at 24 (the frame), face_flags_offset at 32
  // (its bytes), size_classes_offset at 40 (the bytes it decompresses to).
  const auto atlas_error = [&](const std::function<void(std::vector<uint8_t>&)>& patch) {
    auto v = wc::parse_container(wtex_test::build_with_patched_payload(c, wc::SectionType::AtlasLayout, patch), "a.wtex");
    return v.ok() ? std::string() : v.error().message();
  };
  EXPECT_NE(atlas_error([](std::vector<uint8_t>& p) { wtex_test::put<uint64_t>(p, 40, uint64_t{1} << 40); })
                .find("cannot hold"),
            std::string::npos);
  EXPECT_NE(atlas_error([](std::vector<uint8_t>& p) {
              wtex_test::put<uint64_t>(p, 40, wtex_test::get<uint64_t>(p, 40) + 1);
            }),
            "");
  EXPECT_NE(atlas_error([](std::vector<uint8_t>& p) {
              const uint64_t at = wtex_test::get<uint64_t>(p, 24);
              p[at + wtex_test::get<uint64_t>(p, 32) / 2] ^= 0x5A;  // inside the frame
            }),
            "");
  EXPECT_NE(atlas_error([](std::vector<uint8_t>& p) { wtex_test::put<uint64_t>(p, 32, p.size()); }).find("a.wtex"),
            std::string::npos);
  EXPECT_NE(atlas_error([](std::vector<uint8_t>& p) { wtex_test::put<uint32_t>(p, 20, 6u); }).find("stream flags"),
            std::string::npos);
  // Metadata: a u64 text size, then the frame.
  const auto metadata_error = [&](const std::function<void(std::vector<uint8_t>&)>& patch) {
    auto v = wc::parse_container(wtex_test::build_with_patched_payload(c, wc::SectionType::Metadata, patch), "m.wtex");
    return v.ok() ? std::string() : v.error().message();
  };
  EXPECT_NE(metadata_error([](std::vector<uint8_t>& p) { wtex_test::put<uint64_t>(p, 0, uint64_t{1} << 40); })
                .find("above the limit"),
            std::string::npos);
  EXPECT_NE(metadata_error([](std::vector<uint8_t>& p) { p.resize(5); }), "");
  EXPECT_NE(metadata_error([](std::vector<uint8_t>& p) { wtex_test::put<uint64_t>(p, 0, wtex_test::get<uint64_t>(p, 0) - 1); }),
            "");
}
