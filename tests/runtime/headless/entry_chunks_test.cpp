// Chunk planning of the separable decode's grouped entries (runtime/entry_chunks.h).
#include <numeric>

#include <gtest/gtest.h>

#include "runtime/entry_chunks.h"

namespace {
using namespace wtex::runtime;

TEST(EntryChunks, OneChunkWhenEverythingFits) {
  const std::vector<uint32_t> counts{10, 20, 30};
  auto c = plan_entry_chunks(counts, 8, 16, 1 << 20);
  ASSERT_TRUE(c.ok()) << c.error().message();
  ASSERT_EQ(c->size(), 1u);
  EXPECT_EQ(c.value()[0].first_block, 0u);
  EXPECT_EQ(c.value()[0].end_block, 3u);
  EXPECT_EQ(c.value()[0].max_entries, 60u);
}

TEST(EntryChunks, SplitsOnEntryBytesAndCoversEveryBlockOnce) {
  // 8 bytes per entry, 100-byte bindings: at most 12 entries per chunk.
  const std::vector<uint32_t> counts{5, 5, 5, 12, 0, 1, 11, 3};
  auto c = plan_entry_chunks(counts, 8, 4, 100);
  ASSERT_TRUE(c.ok()) << c.error().message();
  uint32_t next = 0;
  for (const EntryChunk& k : c.value()) {
    EXPECT_EQ(k.first_block, next);
    EXPECT_GT(k.end_block, k.first_block);
    uint64_t n = 0;
    for (uint32_t b = k.first_block; b < k.end_block; ++b) n += counts[b];
    EXPECT_EQ(k.max_entries, n);
    EXPECT_LE(n * 8, 100u);
    next = k.end_block;
  }
  EXPECT_EQ(next, counts.size());
  // Greedy: {5,5} {5} {12,0} {1,11} {3}.
  ASSERT_EQ(c->size(), 5u);
  EXPECT_EQ(c.value()[3].first_block, 5u);
}

TEST(EntryChunks, SplitsOnOffsetBytes) {
  // Entries are tiny but each block's per-sample offsets take 40 bytes.
  const std::vector<uint32_t> counts(10, 1);
  auto c = plan_entry_chunks(counts, 8, 40, 100);
  ASSERT_TRUE(c.ok());
  ASSERT_EQ(c->size(), 5u);  // two blocks' offsets per 100-byte binding
  for (const EntryChunk& k : c.value()) EXPECT_EQ(k.end_block - k.first_block, 2u);
}

TEST(EntryChunks, ABlockThatFitsNoBindingIsNamed) {
  const std::vector<uint32_t> counts{1, 50, 1};
  auto c = plan_entry_chunks(counts, 8, 4, 100);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().code(), wtex::ErrorCode::LimitExceeded);
  EXPECT_NE(c.error().message().find("block 1"), std::string::npos) << c.error().message();
}

TEST(EntryChunks, NoBlocksNoChunks) {
  auto c = plan_entry_chunks({}, 8, 4, 100);
  ASSERT_TRUE(c.ok());
  EXPECT_TRUE(c->empty());
}

TEST(EntryChunks, DecodeListIsGroupedByChunkInOrder) {
  const std::vector<EntryChunk> chunks{{0, 3, 0}, {3, 4, 0}, {4, 9, 0}};
  EXPECT_EQ(chunk_of(chunks, 0), 0u);
  EXPECT_EQ(chunk_of(chunks, 2), 0u);
  EXPECT_EQ(chunk_of(chunks, 3), 1u);
  EXPECT_EQ(chunk_of(chunks, 8), 2u);
  const std::vector<uint32_t> blocks{8, 0, 5, 2, 4, 1};
  const ChunkedList s = split_by_chunk(chunks, blocks);
  EXPECT_EQ(s.begin, (std::vector<uint32_t>{0, 3, 3, 6}));
  EXPECT_EQ(s.list, (std::vector<uint32_t>{0, 2, 1, 8, 5, 4}));
}

}  // namespace
