// EntryEncoding::ContextCoded (docs/container.md §2.6.2): the binary range
// coder on its own, round trips of the significance-tree stream over every
// rank and channel count, the writer's refusals and the reader's named
// errors for damaged streams.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <random>

#include "common/container/binary_range_coder.h"
#include "common/container/coefficients_section.h"
#include "common/container/container_reader.h"
#include "sample_container.h"

namespace {

namespace wc = wtex::container;
using wtex::ErrorCode;

TEST(RangeCoder, RoundTripsModelledAndDirectBitsAndCodesSkewedOnesInFewBits) {
  std::mt19937 rng(5);
  std::vector<int> bits;
  std::vector<uint32_t> direct;
  std::vector<int> widths;
  wc::RangeEncoder enc;
  wc::AdaptiveBit contexts[4];
  const double p_one[4] = {0.01, 0.5, 0.9, 0.2};
  for (int i = 0; i < 20000; ++i) {
    const int c = i % 4;
    const int b = std::uniform_real_distribution<double>(0, 1)(rng) < p_one[c] ? 1 : 0;
    bits.push_back(b);
    enc.encode(contexts[c], b);
    if (i % 97 == 0) {
      const int w = static_cast<int>(rng() % 33);
      const uint32_t v = w == 0 ? 0 : static_cast<uint32_t>(rng()) >> (32 - w);
      widths.push_back(w), direct.push_back(v);
      enc.encode_direct(v, w);
    }
  }
  const std::vector<uint8_t> bytes = enc.finish();
  wc::RangeDecoder dec(bytes);
  EXPECT_TRUE(dec.valid_start());
  wc::AdaptiveBit read_contexts[4];
  size_t d = 0;
  for (int i = 0; i < 20000; ++i) {
    ASSERT_EQ(dec.decode(read_contexts[i % 4]), bits[i]) << "decision " << i;
    if (i % 97 == 0) {
      ASSERT_EQ(dec.decode_direct(widths[d]), direct[d]) << "direct field " << d;
      ++d;
    }
  }
  EXPECT_TRUE(dec.at_end());

  // A context that is almost always 0 costs far less than a bit per decision.
  wc::RangeEncoder skewed;
  wc::AdaptiveBit context;
  for (int i = 0; i < 100000; ++i) skewed.encode(context, i % 200 == 0);
  EXPECT_LT(skewed.finish().size() * 8, size_t{100000} / 10);
}

TEST(RangeCoder, ACutStreamOverrunsAndALongerOneIsNotAtItsEnd) {
  wc::RangeEncoder enc;
  wc::AdaptiveBit c;
  for (int i = 0; i < 5000; ++i) enc.encode(c, (i * 7919) % 3 == 0);
  std::vector<uint8_t> bytes = enc.finish();
  auto run = [](std::span<const uint8_t> b) {
    wc::RangeDecoder dec(b);
    wc::AdaptiveBit ctx;
    for (int i = 0; i < 5000; ++i) dec.decode(ctx);
    return std::make_pair(dec.overrun(), dec.at_end());
  };
  EXPECT_EQ(run(bytes), std::make_pair(false, true));
  EXPECT_TRUE(run(std::span<const uint8_t>(bytes).first(bytes.size() - 2)).first);
  bytes.push_back(0);
  EXPECT_EQ(run(bytes), std::make_pair(false, false));
}

struct Shape {
  const char* name;
  std::vector<wc::CoefficientAxis> axes;
  uint32_t channels;
};

std::vector<Shape> shapes() {
  using A = wc::CoefficientAxis;
  const auto db2 = wc::WaveletId::Db2;
  return {
      {"rank2-rgb", {A{16, 16, 3, db2, false, wc::PaddingMode::None}, A{16, 16, 3, db2, false, wc::PaddingMode::None}}, 3},
      {"fish-like", {A{16, 16, 3, db2, false, wc::PaddingMode::None}, A{16, 16, 3, db2, false, wc::PaddingMode::None},
                     A{36, 36, 2, db2, true, wc::PaddingMode::None}}, 3},
      {"rank4-one-channel", {A{8, 8, 2, db2, false, wc::PaddingMode::None}, A{8, 8, 2, db2, false, wc::PaddingMode::None},
                             A{8, 8, 2, db2, true, wc::PaddingMode::None}, A{8, 6, 2, db2, false, wc::PaddingMode::Zero}}, 1},
      {"rank5-four-channels", {A{4, 4, 1, db2, false, wc::PaddingMode::None}, A{4, 4, 1, db2, false, wc::PaddingMode::None},
                               A{6, 6, 1, db2, true, wc::PaddingMode::None}, A{4, 3, 2, db2, false, wc::PaddingMode::Zero},
                               A{2, 2, 1, db2, false, wc::PaddingMode::None}}, 4},
  };
}

// Random sparse blocks: faces with gaps (one near 2^31), an empty block,
// values up to ±INT32_MAX, one block with a scale of its own.
wc::CoefficientSet random_set(const Shape& shape, uint32_t seed) {
  wc::CoefficientSet set;
  set.encoding = wc::EntryEncoding::ContextCoded;
  set.channels = shape.channels;
  set.axes = shape.axes;
  set.decomposition = wc::BlockDecomposition::Separable;
  auto layout = wc::make_index_layout(set.axes);
  EXPECT_TRUE(layout.ok());
  std::mt19937 rng(seed);
  const uint32_t faces[] = {0, 1, 5, 6, 700, (1u << 31) + 3};
  const uint64_t positions = uint64_t{layout->x_length} * layout->y_length * layout->sample_count;
  for (uint32_t fi = 0; fi < std::size(faces); ++fi)
    for (uint32_t c = 0; c < shape.channels; ++c) {
      if ((fi + c) % 4 == 3) continue;  // some faces lack some channels
      wc::CoefficientBlock b;
      b.face = faces[fi];
      b.channel = c;
      b.scale = fi == 2 && c == 0 ? 0.5f : 0.0125f;
      const uint32_t count = fi == 1 && c == 0 ? 0 : static_cast<uint32_t>(1 + rng() % std::min<uint64_t>(positions, 80));
      std::vector<uint32_t> all(positions);
      for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
      std::shuffle(all.begin(), all.end(), rng);
      for (uint32_t k = 0; k < count; ++k) {
        const uint32_t p = all[k];
        const uint32_t x = p % layout->x_length, y = (p / layout->x_length) % layout->y_length;
        b.indices.push_back(wc::pack_index(*layout, x, y, p / (layout->x_length * layout->y_length)));
        const int kind = static_cast<int>(rng() % 10);
        int32_t v = kind < 6 ? 1 + static_cast<int32_t>(rng() % 3) : kind < 9 ? 1 + static_cast<int32_t>(rng() % 5000)
                                                                             : INT32_MAX - static_cast<int32_t>(rng() % 3);
        b.quantized.push_back(rng() % 2 ? -v : v);
      }
      set.blocks.push_back(std::move(b));
    }
  return set;
}

void expect_same_coefficients(const wc::CoefficientSet& set, const wc::CoefficientsView& view) {
  ASSERT_EQ(view.block_count(), set.blocks.size());
  for (const wc::CoefficientBlock& b : set.blocks) {
    auto bi = view.find_block(b.face, b.channel);
    ASSERT_TRUE(bi.has_value()) << "face " << b.face << " channel " << b.channel;
    const wc::BlockInfo info = view.block(*bi);
    EXPECT_EQ(info.scale, b.scale);
    ASSERT_EQ(info.entry_count, b.indices.size());
    std::map<uint32_t, int32_t> expected;
    for (size_t k = 0; k < b.indices.size(); ++k) expected[b.indices[k]] = b.quantized[k];
    int64_t previous = INT64_MAX;
    for (uint64_t e = info.first_entry; e < info.first_entry + info.entry_count; ++e) {
      const uint32_t idx = view.entry_index(e);
      ASSERT_EQ(expected.count(idx), 1u) << "position " << idx << " was not written";
      EXPECT_EQ(view.entry_quantized(e), expected[idx]);
      const int64_t mag = std::llabs(int64_t{view.entry_quantized(e)});
      EXPECT_LE(mag, previous) << "entries are not by descending magnitude";
      previous = mag;
      expected.erase(idx);
    }
  }
}

class ContextCodedShapes : public ::testing::TestWithParam<size_t> {};

TEST_P(ContextCodedShapes, RoundTripRestoresBlocksScalesPositionsAndValues) {
  const Shape shape = shapes()[GetParam()];
  const wc::CoefficientSet set = random_set(shape, 3 + static_cast<uint32_t>(GetParam()));
  auto bytes = wc::serialize_coefficients(set);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  auto view = wc::parse_coefficients(*bytes, "test");
  ASSERT_TRUE(view.ok()) << view.error().message();
  EXPECT_EQ(view->encoding(), wc::EntryEncoding::ContextCoded);
  EXPECT_STREQ(wc::entry_encoding_name(view->encoding()), "context-coded");
  EXPECT_TRUE(view->entries_are_int32());
  EXPECT_EQ(reinterpret_cast<uintptr_t>(view->entry_bytes().data()) % wc::kArrayAlignment, 0u);
  expect_same_coefficients(set, *view);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ContextCodedShapes, ::testing::Range<size_t>(0, 4),
                         [](const auto& info) {
                           std::string n = shapes()[info.param].name;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// Coefficients where a wavelet puts them (the coarse corner, and the same
// places in every channel) cost fewer bytes than through the zstd stream.
TEST(ContextCoded, WaveletLikeBlocksAreSmallerThanCompactZstd) {
  wc::CoefficientSet set = random_set(shapes()[1], 1);
  set.blocks.clear();
  auto layout = wc::make_index_layout(set.axes);
  std::mt19937 rng(9);
  for (uint32_t f = 0; f < 200; ++f) {
    std::vector<uint32_t> places;
    for (int k = 0; k < 60; ++k)  // coarse x, y and sample indices, more of them near 0
      places.push_back(wc::pack_index(*layout, rng() % (1 + rng() % 8), rng() % (1 + rng() % 8), rng() % (1 + rng() % 18)));
    std::sort(places.begin(), places.end());
    places.erase(std::unique(places.begin(), places.end()), places.end());
    for (uint32_t c = 0; c < 3; ++c) {
      wc::CoefficientBlock b{f, c, 0.02f, {}, {}, {}};
      for (uint32_t p : places) {
        if (rng() % 5 == 0) continue;
        b.indices.push_back(p);
        b.quantized.push_back((rng() % 2 ? 1 : -1) * static_cast<int32_t>(1 + rng() % 4));
      }
      set.blocks.push_back(std::move(b));
    }
  }
  auto context = wc::serialize_coefficients(set);
  set.encoding = wc::EntryEncoding::Compact;
  auto zstd = wc::serialize_coefficients(set);
  ASSERT_TRUE(context.ok() && zstd.ok());
  auto a = wc::parse_coefficients(*context, "context"), b = wc::parse_coefficients(*zstd, "zstd");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_LT(a->stored_bytes(), b->stored_bytes() * 9 / 10);
  expect_same_coefficients(set, *a);
}

// What the size search builds to measure the fixed bytes: every block
// empty, so the section holds no entries at all (its arrays' data() may be
// null; the sanitizer build checks that nothing copies from it).
TEST(ContextCoded, OnlyEmptyBlocksRoundTrip) {
  wc::CoefficientSet set = random_set(shapes()[1], 6);
  for (wc::CoefficientBlock& b : set.blocks) b.indices.clear(), b.quantized.clear();
  auto bytes = wc::serialize_coefficients(set);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  auto view = wc::parse_coefficients(*bytes, "empty");
  ASSERT_TRUE(view.ok()) << view.error().message();
  EXPECT_EQ(view->entry_count(), 0u);
  expect_same_coefficients(set, *view);
  set.blocks.clear();  // and no blocks
  auto none = wc::serialize_coefficients(set);
  ASSERT_TRUE(none.ok()) << none.error().message();
  auto no_view = wc::parse_coefficients(*none, "none");
  ASSERT_TRUE(no_view.ok()) << no_view.error().message();
  EXPECT_EQ(no_view->block_count(), 0u);
}

TEST(ContextCoded, WriterRefusesWhatTheTreeCannotHold) {
  const auto refuse = [](auto mutate, const char* what) {
    wc::CoefficientSet set = random_set(shapes()[1], 2);
    mutate(set);
    auto r = wc::serialize_coefficients(set);
    ASSERT_FALSE(r.ok()) << what;
    EXPECT_EQ(r.error().code(), ErrorCode::InvalidArgument) << what;
  };
  refuse([](wc::CoefficientSet& s) { s.blocks[0].quantized[0] = 0; }, "a zero value");
  refuse([](wc::CoefficientSet& s) { s.blocks[0].quantized[0] = INT32_MIN; }, "INT32_MIN");
  refuse([](wc::CoefficientSet& s) { s.blocks[0].indices[1] = s.blocks[0].indices[0]; }, "a repeated position");
  refuse([](wc::CoefficientSet& s) { s.blocks[0].channel = 3; }, "a channel above the count");
  refuse([](wc::CoefficientSet& s) { s.blocks.push_back(s.blocks[0]); }, "two blocks of one face and channel");
}

struct Payload {
  std::vector<uint8_t> bytes;
  wc::CoefficientsHeader header;
  void store() { std::memcpy(bytes.data(), &header, sizeof header); }
};
Payload valid_payload() {
  auto bytes = wc::serialize_coefficients(random_set(shapes()[1], 4));
  EXPECT_TRUE(bytes.ok());
  Payload p{*bytes, {}};
  std::memcpy(&p.header, p.bytes.data(), sizeof p.header);
  return p;
}

// The error a payload gives, or nullopt when it parses.
std::optional<ErrorCode> parse_error(const Payload& p) {
  auto v = wc::parse_coefficients(p.bytes, "bad.wtex coefficients");
  if (v.ok()) return std::nullopt;
  EXPECT_NE(v.error().message().find("bad.wtex coefficients"), std::string::npos) << v.error().message();
  return v.error().code();
}

TEST(ContextCoded, DamagedStreamsAndHeadersAreNamed) {
  {
    Payload p = valid_payload();
    p.header.compact_frame_bytes -= 3;  // the stream now ends early
    p.store();
    EXPECT_EQ(parse_error(p), ErrorCode::Truncated);
  }
  {
    Payload p = valid_payload();
    p.bytes.insert(p.bytes.begin() + static_cast<std::ptrdiff_t>(p.header.block_table_offset + p.header.compact_frame_bytes), 0x00);
    p.header.compact_frame_bytes += 1;  // a byte after the stream's end
    p.store();
    EXPECT_EQ(parse_error(p), ErrorCode::InvalidData);
  }
  {
    Payload p = valid_payload();
    p.bytes[p.header.block_table_offset] = 1;  // an encoder's first byte is 0
    EXPECT_EQ(parse_error(p), ErrorCode::InvalidData);
  }
  for (const int delta : {-1, 1}) {
    Payload p = valid_payload();
    p.header.entry_count += delta;
    p.store();
    EXPECT_EQ(parse_error(p), ErrorCode::InvalidData) << "entry count " << delta;
    Payload q = valid_payload();
    q.header.block_count += delta;
    q.store();
    EXPECT_TRUE(parse_error(q).has_value()) << "block count " << delta;
  }
  {
    Payload p = valid_payload();
    p.header.compact_raw_bytes = 10;
    p.store();
    EXPECT_EQ(parse_error(p), ErrorCode::InvalidData);
  }
  {
    Payload p = valid_payload();
    p.header.entry_count = uint64_t{1} << 31;  // would expand past the 4 GiB limit
    p.store();
    EXPECT_TRUE(parse_error(p).has_value());
  }
}

// Every single-byte change of the stream is either refused or decodes to
// something the section's checks accept: never a crash or a hang (the
// sanitizer build runs this too).
TEST(ContextCoded, EveryByteFlipEndsInAResultOrANamedError) {
  const Payload p = valid_payload();
  size_t refused = 0;
  for (uint64_t i = p.header.block_table_offset; i < p.header.block_table_offset + p.header.compact_frame_bytes; ++i) {
    Payload q = p;
    q.bytes[i] ^= 0x24;
    if (parse_error(q).has_value()) ++refused;
  }
  EXPECT_GT(refused, p.header.compact_frame_bytes / 2);
}

TEST(ContextCoded, WholeContainerRoundTripsThroughTheReader) {
  wc::ContainerContents contents = wtex_test::make_sample_contents(wtex_test::Storage::Paper);
  contents.coefficients->encoding = wc::EntryEncoding::ContextCoded;
  const std::vector<uint8_t> file = wtex_test::build_bytes(contents);
  auto parsed = wc::parse_container(file, "context.wtex");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message();
  ASSERT_TRUE(parsed->coefficients.has_value());
  expect_same_coefficients(*contents.coefficients, *parsed->coefficients);
}

}  // namespace
