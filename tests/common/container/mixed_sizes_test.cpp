// An atlas whose faces own patches of different sides (payload major 2,
// docs/container.md §2.3): it round-trips with its coefficient blocks, a
// uniform layout keeps the major-1 bytes, and the reader refuses size
// classes and block entries that do not fit.
#include <gtest/gtest.h>

#include "common/container/container_reader.h"
#include "common/container/container_report.h"
#include "sample_container.h"

namespace wc = wtex::container;

namespace {

wc::ContainerContents mixed_contents() { return wtex_test::make_mixed_sample_contents(); }

uint16_t atlas_major(const std::vector<uint8_t>& file) {
  const size_t i = wtex_test::section_index(file, wc::SectionType::AtlasLayout);
  return wtex_test::get<uint16_t>(file, wtex_test::record_offset(file, i) + 4);
}

TEST(MixedPatchSizes, RoundTripAtlasAndBlocks) {
  const wc::ContainerContents c = mixed_contents();
  const std::vector<uint8_t> file = wtex_test::build_bytes(c);
  EXPECT_EQ(atlas_major(file), wc::kAtlasMixedPayloadMajor);
  auto v = wc::parse_container(file, "mixed.wtex");
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_EQ(v->atlas, c.atlas);
  EXPECT_EQ(v->atlas.patch_size, 4u);
  EXPECT_EQ(v->atlas.side(1), 2u);
  EXPECT_EQ(v->atlas.side(3), 4u);
  ASSERT_TRUE(v->coefficients.has_value());
  EXPECT_EQ(v->coefficients->block_count(), c.coefficients->blocks.size());
  EXPECT_EQ(v->coefficients->entry_count(), [&] {
    uint64_t n = 0;
    for (const auto& b : c.coefficients->blocks) n += b.indices.size();
    return n;
  }());
}

TEST(MixedPatchSizes, EqualSidesKeepTheUniformBytes) {
  const wc::ContainerContents sample = wtex_test::make_sample_contents();
  wc::ContainerContents c = sample;
  auto atlas = wc::atlas_with_sides(c.atlas, {4, 4, 4, 4});
  ASSERT_TRUE(atlas.ok()) << atlas.error().message();
  EXPECT_FALSE(atlas->mixed_sizes());
  c.atlas = *atlas;
  const std::vector<uint8_t> file = wtex_test::build_bytes(c);
  EXPECT_EQ(atlas_major(file), wc::kAtlasPayloadMajor);
  EXPECT_EQ(file, wtex_test::build_bytes(sample));
}

TEST(MixedPatchSizes, WriterRefusesSidesThatAreNotPowersOfTwo) {
  const wc::AtlasLayout base = wtex_test::make_sample_contents().atlas;
  EXPECT_EQ(wc::atlas_with_sides(base, {4, 3, 2, 4}).error().code(), wtex::ErrorCode::InvalidArgument);
  EXPECT_EQ(wc::atlas_with_sides(base, {4, 2, 4}).error().code(), wtex::ErrorCode::InvalidArgument);
}

TEST(MixedPatchSizes, ReaderRefusesAnEntryOutsideItsFacesPatch) {
  wc::ContainerContents c = mixed_contents();
  auto layout = wc::make_index_layout(c.coefficients->axes).value();
  for (wc::CoefficientBlock& b : c.coefficients->blocks)
    if (b.face == 1) b.indices[0] = wc::pack_index(layout, 3, 0, wc::unpack_index(layout, b.indices[0]).sample);
  auto w = wc::make_writer(c);
  ASSERT_TRUE(w.ok());
  auto bytes = w->build();
  ASSERT_TRUE(bytes.ok());
  auto v = wc::parse_container(*bytes, "mixed.wtex");
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().code(), wtex::ErrorCode::OutOfBounds);
  EXPECT_NE(v.error().message().find("outside its 2x2 patch"), std::string::npos) << v.error().message();
}

TEST(MixedPatchSizes, ReaderRefusesBadSizeClasses) {
  const wc::ContainerContents c = mixed_contents();
  const uint64_t classes = wtex_test::get<uint64_t>(wtex_test::section_payload(c, wc::SectionType::AtlasLayout), 40);
  auto with_classes = [&](std::vector<uint8_t> values) {
    std::vector<uint8_t> file =
        wtex_test::build_with_patched_payload(c, wc::SectionType::AtlasLayout, [&](std::vector<uint8_t>& p) {
          std::copy(values.begin(), values.end(), p.begin() + static_cast<ptrdiff_t>(classes));
        });
    auto v = wc::parse_container(file, "mixed.wtex");
    return v.ok() ? std::string() : v.error().message();
  };
  EXPECT_NE(with_classes({2, 2, 2, 2}).find("same size class"), std::string::npos);
  EXPECT_NE(with_classes({2, 3, 1, 2}).find("size class 3"), std::string::npos);
  EXPECT_NE(with_classes({1, 1, 1, 0}).find("size class 0"), std::string::npos);
  // Valid classes, but face 0's 4x4 blocks no longer fit its 2x2 patch.
  EXPECT_NE(with_classes({1, 2, 1, 2}).find("of face 0 has an entry"), std::string::npos);
}

}  // namespace

namespace {

TEST(MixedPatchSizes, InspectReportCountsFacesPerSide) {
  const std::vector<uint8_t> file = wtex_test::build_bytes(mixed_contents());
  auto v = wc::parse_container(file, "mixed.wtex");
  ASSERT_TRUE(v.ok()) << v.error().message();
  const nlohmann::json report = wc::describe_container("mixed.wtex", &v->layout, &*v, nullptr);
  const std::string text = wc::format_report_text(report);
  EXPECT_NE(text.find("atlas patch sides (largest 4): 2: 2 faces; 4: 2 faces;"), std::string::npos) << text;
  // A uniform file's report has no such line.
  auto u = wc::parse_container(wtex_test::build_bytes(wtex_test::make_sample_contents()), "uniform.wtex");
  ASSERT_TRUE(u.ok());
  EXPECT_EQ(wc::format_report_text(wc::describe_container("uniform.wtex", &u->layout, &*u, nullptr)).find("patch sides"),
            std::string::npos);
}

}  // namespace

namespace {

TEST(MixedPatchSizes, OneSideReadersRefuseThemByName) {
  EXPECT_TRUE(wc::require_one_patch_side(wtex_test::make_sample_contents().atlas, "u.wtex", "wtex-eval").ok());
  const wtex::Status st = wc::require_one_patch_side(mixed_contents().atlas, "m.wtex", "wtex-eval");
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), wtex::ErrorCode::Unsupported);
  EXPECT_EQ(st.error().detail(),
            "m.wtex: its faces have patches of different sides (up to 4); wtex-eval handles atlases of one patch side only");
}

}  // namespace
