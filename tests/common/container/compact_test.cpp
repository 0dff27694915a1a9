// EntryEncoding::Compact: round trip of quantized coefficients through the
// zstd varint stream, and the named errors of damaged compact payloads.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <map>
#include <random>

#include "common/container/byte_io.h"
#include "common/container/compact_coefficients.h"
#include "common/container/container_reader.h"
#include "common/container/limits.h"
#include "common/container/zstd_frame.h"
#include "sample_container.h"

namespace {

namespace wc = wtex::container;
using wtex::ErrorCode;

// Rank-4 blocks (x 8, y 8, 8 periodic views, 6 lights padded to 8) with
// random sparse quantized values, some of equal magnitude.
wc::CoefficientSet random_compact_set(uint32_t faces, uint32_t per_block, uint32_t seed) {
  wc::CoefficientSet set;
  set.encoding = wc::EntryEncoding::Compact;
  set.channels = 3;
  set.axes = {{8, 8, 2, wc::WaveletId::Db2, false, wc::PaddingMode::None},
              {8, 8, 2, wc::WaveletId::Db2, false, wc::PaddingMode::None},
              {8, 8, 2, wc::WaveletId::Db2, true, wc::PaddingMode::None},
              {8, 6, 2, wc::WaveletId::Db2, false, wc::PaddingMode::Zero}};
  auto layout = wc::make_index_layout(set.axes);
  EXPECT_TRUE(layout.ok());
  std::mt19937 rng(seed);
  for (uint32_t f = faces; f-- > 0;)  // reverse order: the writer sorts blocks
    for (uint32_t c = 0; c < 3; ++c) {
      wc::CoefficientBlock b;
      b.face = f * 3;  // gaps between faces exercise the face deltas
      b.channel = c;
      b.scale = 0.01f * static_cast<float>(c + 1);
      std::vector<uint32_t> positions(8 * 8 * 64);
      for (uint32_t i = 0; i < positions.size(); ++i) positions[i] = i;
      std::shuffle(positions.begin(), positions.end(), rng);
      for (uint32_t k = 0; k < per_block; ++k) {
        const uint32_t p = positions[k];
        b.indices.push_back(wc::pack_index(*layout, p % 8, (p / 8) % 8, p / 64));
        const int32_t v = static_cast<int32_t>(rng() % 2000) - 1000;
        b.quantized.push_back(v == 0 ? 1 : v);
      }
      set.blocks.push_back(std::move(b));
    }
  return set;
}

TEST(CompactCoefficients, RoundTripRestoresPositionsValuesAndMagnitudeOrder) {
  const wc::CoefficientSet set = random_compact_set(5, 120, 7);
  auto bytes = wc::serialize_coefficients(set);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message();
  auto view = wc::parse_coefficients(*bytes, "test");
  ASSERT_TRUE(view.ok()) << view.error().message();
  EXPECT_EQ(view->encoding(), wc::EntryEncoding::Compact);
  EXPECT_TRUE(view->entries_are_int32());
  ASSERT_EQ(view->block_count(), set.blocks.size());
  ASSERT_EQ(view->entry_count(), uint64_t{5} * 3 * 120);
  // The expanded arrays have the documented uploadable layout.
  EXPECT_EQ(view->block_table_bytes().size(), set.blocks.size() * sizeof(wc::BlockRecord));
  EXPECT_EQ(view->entry_bytes().size(), view->entry_count() * sizeof(wc::EntryRecord));
  EXPECT_EQ(reinterpret_cast<uintptr_t>(view->entry_bytes().data()) % wc::kArrayAlignment, 0u);
  // Compact must actually be smaller than the 8-byte entries.
  EXPECT_LT(view->stored_bytes(), view->entry_count() * sizeof(wc::EntryRecord));

  for (const wc::CoefficientBlock& b : set.blocks) {
    auto bi = view->find_block(b.face, b.channel);
    ASSERT_TRUE(bi.has_value());
    const wc::BlockInfo info = view->block(*bi);
    EXPECT_EQ(info.scale, b.scale);
    ASSERT_EQ(info.entry_count, b.indices.size());
    std::map<uint32_t, int32_t> expected;
    for (size_t k = 0; k < b.indices.size(); ++k) expected[b.indices[k]] = b.quantized[k];
    int64_t previous = INT64_MAX;
    uint32_t previous_index = 0;
    for (uint64_t e = info.first_entry; e < info.first_entry + info.entry_count; ++e) {
      const uint32_t idx = view->entry_index(e);
      ASSERT_EQ(expected.count(idx), 1u) << "position " << idx << " was not written";
      EXPECT_EQ(view->entry_quantized(e), expected[idx]);
      EXPECT_FLOAT_EQ(view->entry_value(info, e), static_cast<float>(expected[idx]) * b.scale);
      const int64_t mag = std::llabs(view->entry_quantized(e));
      EXPECT_LE(mag, previous) << "entries are not by descending magnitude";
      if (mag == previous) {
        EXPECT_GT(idx, previous_index) << "ties are not by ascending index";
      }
      previous = mag;
      previous_index = idx;
      expected.erase(idx);
    }
  }
}

// The writer sorts a compact block only when it is not in index order (the
// encoder's are): both orders, and serializing without the reader's check,
// give the same bytes; a repeated position is refused either way.
TEST(CompactCoefficients, EntryOrderAndTheReadBackCheckDoNotChangeTheBytes) {
  const wc::CoefficientSet shuffled = random_compact_set(4, 90, 11);
  wc::CoefficientSet in_order = shuffled;
  for (wc::CoefficientBlock& b : in_order.blocks) {
    std::vector<size_t> perm(b.indices.size());
    for (size_t i = 0; i < perm.size(); ++i) perm[i] = i;
    std::sort(perm.begin(), perm.end(), [&](size_t x, size_t y) { return b.indices[x] < b.indices[y]; });
    wc::CoefficientBlock sorted = b;
    for (size_t i = 0; i < perm.size(); ++i) {
      sorted.indices[i] = b.indices[perm[i]];
      sorted.quantized[i] = b.quantized[perm[i]];
    }
    b = std::move(sorted);
  }
  auto from_shuffled = wc::serialize_coefficients(shuffled);
  auto from_sorted = wc::serialize_coefficients(in_order);
  ASSERT_TRUE(from_shuffled.ok() && from_sorted.ok());
  EXPECT_EQ(*from_shuffled, *from_sorted);
  in_order.check_by_reading = false;
  auto unchecked = wc::serialize_coefficients(in_order);
  ASSERT_TRUE(unchecked.ok());
  EXPECT_EQ(*unchecked, *from_sorted);

  for (const bool sorted : {true, false}) {
    wc::CoefficientSet repeated = sorted ? in_order : shuffled;
    wc::CoefficientBlock& b = repeated.blocks[2];
    b.indices[1] = b.indices[0];  // in index order the repeat is adjacent; shuffled it is not
    auto r = wc::serialize_coefficients(repeated);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message().find("repeats a position"), std::string::npos) << r.error().message();
  }
}

TEST(CompactCoefficients, ViewCopiesKeepTheExpandedArraysAlive) {
  std::optional<wc::CoefficientsView> copy;
  uint32_t first_index = 0;
  {
    auto bytes = wc::serialize_coefficients(random_compact_set(2, 10, 3));
    ASSERT_TRUE(bytes.ok());
    auto view = wc::parse_coefficients(*bytes, "test");
    ASSERT_TRUE(view.ok());
    first_index = view->entry_index(0);
    copy = *view;
  }
  EXPECT_EQ(copy->entry_index(0), first_index);
}

TEST(CompactCoefficients, WholeContainerRoundTripsThroughTheReader) {
  wc::ContainerContents contents = wtex_test::make_sample_contents(wtex_test::Storage::Paper);
  contents.coefficients->encoding = wc::EntryEncoding::Compact;
  const std::vector<uint8_t> file = wtex_test::build_bytes(contents);
  auto parsed = wc::parse_container(file, "compact.wtex");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message();
  ASSERT_TRUE(parsed->coefficients.has_value());
  size_t total = 0;
  for (const auto& b : contents.coefficients->blocks) total += b.indices.size();
  EXPECT_EQ(parsed->coefficients->entry_count(), total);
}

// Payload header fields of a valid compact payload.
struct CompactPayload {
  std::vector<uint8_t> bytes;
  wc::CoefficientsHeader header;
};
CompactPayload valid_payload() {
  auto bytes = wc::serialize_coefficients(random_compact_set(3, 40, 11));
  EXPECT_TRUE(bytes.ok());
  CompactPayload p{*bytes, {}};
  std::memcpy(&p.header, p.bytes.data(), sizeof p.header);
  return p;
}
void store_header(CompactPayload& p) { std::memcpy(p.bytes.data(), &p.header, sizeof p.header); }

TEST(CompactCoefficients, TruncatedZstdStreamIsNamed) {
  CompactPayload p = valid_payload();
  p.header.compact_frame_bytes -= 9;  // the frame now ends early
  store_header(p);
  auto view = wc::parse_coefficients(p.bytes, "cut.wtex coefficients");
  ASSERT_FALSE(view.ok());
  EXPECT_EQ(view.error().code(), ErrorCode::Truncated);
  EXPECT_NE(view.error().message().find("cut.wtex coefficients"), std::string::npos);
  EXPECT_NE(view.error().message().find("zstd"), std::string::npos);
}

TEST(CompactCoefficients, CorruptZstdBytesAreRefused) {
  CompactPayload p = valid_payload();
  for (uint64_t i = p.header.block_table_offset + 8; i < p.header.block_table_offset + p.header.compact_frame_bytes; i += 7)
    p.bytes[i] ^= 0x5A;
  auto view = wc::parse_coefficients(p.bytes, "noise");
  ASSERT_FALSE(view.ok());
  EXPECT_TRUE(view.error().code() == ErrorCode::InvalidData || view.error().code() == ErrorCode::Truncated)
      << view.error().message();
}

TEST(CompactCoefficients, DeclaredSizeAboveCapIsRefusedBeforeDecompressing) {
  CompactPayload p = valid_payload();
  p.header.compact_raw_bytes = wtex::container::limits::kMaxCompactRawBytes + 1;
  store_header(p);
  auto view = wc::parse_coefficients(p.bytes, "big");
  ASSERT_FALSE(view.ok());
  EXPECT_EQ(view.error().code(), ErrorCode::LimitExceeded);
  EXPECT_NE(view.error().message().find("decompressed bytes"), std::string::npos);
}

TEST(CompactCoefficients, DeclaredSizeDifferentFromTheFrameIsRefused) {
  CompactPayload p = valid_payload();
  p.header.compact_raw_bytes += 1;
  store_header(p);
  auto view = wc::parse_coefficients(p.bytes, "size");
  ASSERT_FALSE(view.ok());
  EXPECT_EQ(view.error().code(), ErrorCode::InvalidData);
}

TEST(CompactCoefficients, EntryCountTheStreamCannotHoldIsRefused) {
  CompactPayload p = valid_payload();
  p.header.entry_count = wc::limits::kMaxEntries;  // would be 16 GiB expanded
  store_header(p);
  auto view = wc::parse_coefficients(p.bytes, "count");
  ASSERT_FALSE(view.ok());
  EXPECT_EQ(view.error().code(), ErrorCode::InvalidData);
  EXPECT_NE(view.error().message().find("cannot hold"), std::string::npos);
}

// A well-formed stream whose one entry lies outside the 8x8x64 block.
TEST(CompactCoefficients, IndexOutsideTheBlockShapeIsOutOfBounds) {
  CompactPayload p = valid_payload();
  std::vector<wc::BlockRecord> blocks = {wc::BlockRecord{0, 0, 0, 1, 0.5f, 0}};
  std::vector<wc::EntryRecord> entries = {wc::EntryRecord{8u * 8u * 64u * 2u, std::bit_cast<uint32_t>(int32_t{5})}};
  const std::vector<uint8_t> raw = wc::compact_raw_stream(blocks, entries);
  auto frame = wc::zstd_compress(raw, 3);
  ASSERT_TRUE(frame.ok());
  wc::CoefficientsHeader h = p.header;
  h.block_count = 1;
  h.entry_count = 1;
  h.compact_frame_bytes = frame->size();
  h.compact_raw_bytes = raw.size();
  std::vector<uint8_t> payload(h.block_table_offset + frame->size(), 0);
  std::memcpy(payload.data(), &h, sizeof h);
  std::memcpy(payload.data() + h.block_table_offset, frame->data(), frame->size());
  auto view = wc::parse_coefficients(payload, "index");
  ASSERT_FALSE(view.ok());
  EXPECT_EQ(view.error().code(), ErrorCode::OutOfBounds);
  EXPECT_NE(view.error().message().find("outside the block shape"), std::string::npos);
}

TEST(CompactCoefficients, StreamWithTrailingBytesIsRefused) {
  std::vector<wc::BlockRecord> blocks = {wc::BlockRecord{0, 0, 0, 1, 0.5f, 0}};
  std::vector<wc::EntryRecord> entries = {wc::EntryRecord{3, std::bit_cast<uint32_t>(int32_t{-2})}};
  std::vector<uint8_t> raw = wc::compact_raw_stream(blocks, entries);
  auto ok = wc::expand_compact_stream(raw, 1, 1, "s");
  ASSERT_TRUE(ok.ok()) << ok.error().message();
  raw.push_back(0);
  auto bad = wc::expand_compact_stream(raw, 1, 1, "s");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code(), ErrorCode::InvalidData);
  raw.resize(raw.size() - 2);  // now ends inside the values
  auto cut = wc::expand_compact_stream(raw, 1, 1, "s");
  ASSERT_FALSE(cut.ok());
}

}  // namespace
