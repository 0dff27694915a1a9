// Writing a container with every section and reading it back gives the same
// values, for both the float and the paper storage.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/container/container_reader.h"
#include "sample_container.h"

namespace wc = wtex::container;
using wtex_test::Storage;

namespace {

// The order the writer promises: descending magnitude, ties by index.
std::vector<size_t> expected_order(const wc::CoefficientBlock& b, bool f32) {
  std::vector<size_t> order(b.indices.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto mag = [&](size_t i) { return f32 ? std::fabs(double(b.values[i])) : std::fabs(double(b.quantized[i])); };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t c) {
    return mag(a) != mag(c) ? mag(a) > mag(c) : b.indices[a] < b.indices[c];
  });
  return order;
}

void expect_same_coefficients(const wc::CoefficientSet& set, const wc::CoefficientsView& view) {
  const bool f32 = set.encoding == wc::EntryEncoding::Float32;
  EXPECT_EQ(view.encoding(), set.encoding);
  EXPECT_EQ(view.channels(), set.channels);
  EXPECT_EQ(view.axes(), set.axes);
  ASSERT_EQ(view.block_count(), set.blocks.size());
  uint64_t total = 0;
  for (const wc::CoefficientBlock& b : set.blocks) {
    auto found = view.find_block(b.face, b.channel);
    ASSERT_TRUE(found.has_value()) << "face " << b.face << " channel " << b.channel;
    wc::BlockInfo info = view.block(*found);
    EXPECT_EQ(info.face, b.face);
    EXPECT_EQ(info.channel, b.channel);
    EXPECT_EQ(info.scale, b.scale);
    ASSERT_EQ(info.entry_count, b.indices.size());
    auto order = expected_order(b, f32);
    for (size_t k = 0; k < order.size(); ++k) {
      const uint64_t e = info.first_entry + k;
      EXPECT_EQ(view.entry_index(e), b.indices[order[k]]);
      if (f32) {
        EXPECT_EQ(view.entry_value(info, e), b.values[order[k]] * b.scale);
      } else {
        EXPECT_EQ(view.entry_quantized(e), b.quantized[order[k]]);
        EXPECT_FLOAT_EQ(view.entry_value(info, e), float(b.quantized[order[k]]) * b.scale);
      }
    }
    total += b.indices.size();
  }
  EXPECT_EQ(view.entry_count(), total);
  EXPECT_FALSE(view.find_block(2, 1).has_value());  // the sample leaves this block out
  EXPECT_FALSE(view.find_block(99, 0).has_value());
}

void round_trip(Storage storage, const std::string& dir_name) {
  wc::ContainerContents c = wtex_test::make_sample_contents(storage);
  auto path = wtex_test::scratch_dir(dir_name) / "sample.wtex";
  auto st = wc::write_container(path, c);
  ASSERT_TRUE(st.ok()) << st.error().message();
  auto read = wc::read_container(path);
  ASSERT_TRUE(read.ok()) << read.error().message();
  const wc::ContainerView& v = read->view();
  EXPECT_EQ(v.metadata, c.metadata);
  EXPECT_EQ(v.mesh, c.mesh);
  EXPECT_EQ(v.atlas, c.atlas);
  ASSERT_TRUE(v.diffuse.has_value());
  EXPECT_EQ(*v.diffuse, *c.diffuse);
  ASSERT_TRUE(v.specular.has_value());
  EXPECT_EQ(*v.specular, *c.specular);
  ASSERT_TRUE(v.coefficients.has_value());
  expect_same_coefficients(*c.coefficients, *v.coefficients);
  // The file holds exactly what build() produces: the disk and memory paths agree.
  EXPECT_TRUE(std::equal(read->bytes().begin(), read->bytes().end(), wtex_test::build_bytes(c).begin()));
}

}  // namespace

TEST(ContainerRoundTrip, FloatStorageKeepsEveryValue) { round_trip(Storage::Float, "rt_float"); }

TEST(ContainerRoundTrip, PaperStorageKeepsEveryValue) { round_trip(Storage::Paper, "rt_paper"); }

TEST(ContainerRoundTrip, SectionsAreAlignedAndReadBufferIsAligned) {
  wc::ContainerContents c = wtex_test::make_sample_contents();
  auto path = wtex_test::scratch_dir("aligned") / "a.wtex";
  ASSERT_TRUE(wc::write_container(path, c).ok());
  auto read = wc::read_container(path);
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(read->view().layout.sections.size(), 6u);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(read->bytes().data()) % wc::kDefaultAlignment, 0u);
  for (const wc::SectionInfo& s : read->view().layout.sections) {
    EXPECT_EQ(s.record.offset % wc::kDefaultAlignment, 0u);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(s.payload.data()) % wc::kDefaultAlignment, 0u);
  }
  // The coefficient arrays are views into the file's bytes, not copies.
  const auto& k = *read->view().coefficients;
  EXPECT_GE(k.entry_bytes().data(), read->bytes().data());
  EXPECT_LE(k.entry_bytes().data() + k.entry_bytes().size(), read->bytes().data() + read->bytes().size());
  EXPECT_EQ(reinterpret_cast<uintptr_t>(k.entry_bytes().data()) % wc::kArrayAlignment, 0u);
}

TEST(ContainerRoundTrip, OptionalSectionsMayBeAbsent) {
  wc::ContainerContents c = wtex_test::make_sample_contents();
  c.coefficients.reset();
  c.specular.reset();
  c.metadata.method = "model-only";
  auto bytes = wtex_test::build_bytes(c);
  auto v = wc::parse_container(bytes, "model-only.wtex");
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_FALSE(v->coefficients.has_value());
  EXPECT_FALSE(v->specular.has_value());
  EXPECT_TRUE(v->diffuse.has_value());
}

TEST(ContainerRoundTrip, CodedDiffuseBlobIsKeptOpaque) {
  wc::ContainerContents c = wtex_test::make_sample_contents();
  wc::DiffuseParams d;
  d.codec = wc::DiffuseCodec::Coded;
  d.width = 8;
  d.height = 8;
  d.channels = 3;
  d.coded_format = 7;
  d.coded = {1, 2, 3, 250, 0, 9};
  c.diffuse = d;
  auto v = wc::parse_container(wtex_test::build_bytes(c), "coded.wtex");
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_EQ(*v->diffuse, d);
}

TEST(ContainerRoundTrip, NewerMinorVersionIsReadable) {
  auto bytes = wtex_test::build_bytes(wtex_test::make_sample_contents());
  auto h = wtex_test::get<wc::FileHeader>(bytes, 0);
  h.minor = 9;
  wtex_test::put(bytes, 0, h);
  size_t mesh = wtex_test::section_index(bytes, wc::SectionType::Mesh);
  auto r = wtex_test::get<wc::SectionRecord>(bytes, wtex_test::record_offset(bytes, mesh));
  r.payload_minor = 3;
  wtex_test::put(bytes, wtex_test::record_offset(bytes, mesh), r);
  wtex_test::reseal(bytes);
  auto v = wc::parse_container(bytes, "newer.wtex");
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_EQ(v->layout.header.minor, 9);
}

TEST(ContainerRoundTrip, UnknownOptionalSectionIsSkipped) {
  auto w = wc::make_writer(wtex_test::make_sample_contents());
  ASSERT_TRUE(w.ok());
  w->add_raw(wc::RawSection{0x1234, 1, 0, 0, {1, 2, 3}});
  auto bytes = w->build();
  ASSERT_TRUE(bytes.ok());
  auto v = wc::parse_container(*bytes, "extra.wtex");
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_EQ(v->layout.sections.size(), 7u);
  EXPECT_STREQ(wc::section_type_name(0x1234), "unknown");
}

TEST(CoefficientIndex, PacksXThenYThenFlatSample) {
  std::vector<wc::CoefficientAxis> axes = {{16, 16, 4, wc::WaveletId::Db2, false, wc::PaddingMode::None},
                                           {16, 16, 4, wc::WaveletId::Db2, false, wc::PaddingMode::None},
                                           {36, 36, 2, wc::WaveletId::Db2, true, wc::PaddingMode::None},
                                           {5, 5, 0, wc::WaveletId::None, false, wc::PaddingMode::None}};
  auto l = wc::make_index_layout(axes);
  ASSERT_TRUE(l.ok());
  EXPECT_EQ(l->x_bits, 4u);
  EXPECT_EQ(l->y_bits, 4u);
  EXPECT_EQ(l->sample_count, 180u);
  const uint32_t per_axis[2] = {7, 3};
  uint32_t sample = wc::flat_sample_index(axes, per_axis);
  EXPECT_EQ(sample, 7u * 5 + 3);
  uint32_t packed = wc::pack_index(*l, 9, 14, sample);
  EXPECT_EQ(packed, 9u | (14u << 4) | (sample << 8));
  EXPECT_EQ(wc::unpack_index(*l, packed), (wc::UnpackedIndex{9, 14, sample}));
}

TEST(CoefficientIndex, NonPowerOfTwoPatchStillRoundTrips) {
  std::vector<wc::CoefficientAxis> axes = {{12, 12, 2, wc::WaveletId::Db2, false, wc::PaddingMode::None},
                                           {12, 10, 2, wc::WaveletId::Db2, false, wc::PaddingMode::Zero}};
  auto l = wc::make_index_layout(axes);
  ASSERT_TRUE(l.ok());
  EXPECT_EQ(l->x_bits, 4u);  // 0..11 needs 4 bits
  for (uint32_t y = 0; y < 12; ++y)
    for (uint32_t x = 0; x < 12; ++x) EXPECT_EQ(wc::unpack_index(*l, wc::pack_index(*l, x, y, 0)), (wc::UnpackedIndex{x, y, 0}));
}

TEST(CoefficientIndex, ShapeTooLargeFor32BitsIsLimitExceeded) {
  // 16x16 spatial (8 bits) leaves 24 bits; 65536 * 512 samples need 25.
  std::vector<wc::CoefficientAxis> axes = {{16, 16, 0, wc::WaveletId::None, false, wc::PaddingMode::None},
                                           {16, 16, 0, wc::WaveletId::None, false, wc::PaddingMode::None},
                                           {65536, 65536, 0, wc::WaveletId::None, true, wc::PaddingMode::None},
                                           {512, 512, 0, wc::WaveletId::None, true, wc::PaddingMode::None}};
  auto l = wc::make_index_layout(axes);
  ASSERT_FALSE(l.ok());
  EXPECT_EQ(l.error().code(), wtex::ErrorCode::LimitExceeded);
  // The paper's 4-D BRDF tensor (32, 16, 32, 16) on 16x16 patches fits.
  axes[2].length = axes[2].original_length = 32;
  axes[3].length = axes[3].original_length = 16;
  axes.push_back(axes[2]);
  axes.push_back(axes[3]);
  EXPECT_TRUE(wc::make_index_layout(axes).ok());
}

TEST(CoefficientEntries, EveryBlockIsSortedByDescendingMagnitude) {
  auto bytes = wtex_test::build_bytes(wtex_test::make_sample_contents());
  auto v = wc::parse_container(bytes, "sorted.wtex");
  ASSERT_TRUE(v.ok());
  const auto& k = *v->coefficients;
  for (size_t b = 0; b < k.block_count(); ++b) {
    wc::BlockInfo info = k.block(b);
    for (uint64_t e = info.first_entry + 1; e < info.first_entry + info.entry_count; ++e)
      EXPECT_GE(std::fabs(k.entry_value(info, e - 1)), std::fabs(k.entry_value(info, e)));
  }
}

// A memory buffer at any address parses the same (records are memcpy'd, never
// cast), which is what a fuzzer hands the reader.
TEST(ContainerRoundTrip, UnalignedBufferParsesTheSame) {
  wc::ContainerContents c = wtex_test::make_sample_contents();
  auto bytes = wtex_test::build_bytes(c);
  std::vector<uint8_t> shifted(bytes.size() + 1);
  std::copy(bytes.begin(), bytes.end(), shifted.begin() + 1);
  auto v = wc::parse_container(std::span<const uint8_t>(shifted).subspan(1), "unaligned.wtex");
  ASSERT_TRUE(v.ok()) << v.error().message();
  EXPECT_EQ(v->mesh, c.mesh);
  expect_same_coefficients(*c.coefficients, *v->coefficients);
}
