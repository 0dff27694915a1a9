// Damaged variants of a valid container: truncations at every section
// boundary and at random offsets, and random byte flips. Each variant must
// give an error (or, where checksums are skipped, possibly a valid parse),
// never a crash. Under the asan preset this also proves no out-of-bounds read.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "common/container/container_reader.h"
#include "sample_container.h"

namespace wc = wtex::container;

namespace {

const char* const kName = "damaged.wtex";

std::vector<uint8_t> good() { return wtex_test::build_bytes(wtex_test::make_sample_contents()); }

void expect_named_error(const std::vector<uint8_t>& bytes, const std::string& what) {
  auto r = wc::parse_container(bytes, kName);
  ASSERT_FALSE(r.ok()) << what << " parsed as valid";
  EXPECT_NE(r.error().message().find(kName), std::string::npos) << what << ": " << r.error().message();
}

}  // namespace

TEST(ContainerCorruption, TruncationAtEverySectionBoundaryIsAnError) {
  const auto bytes = good();
  auto layout = wc::parse_layout(bytes, kName);
  ASSERT_TRUE(layout.ok());
  std::set<uint64_t> cuts = {0, 1, 7, 8, 63, 64, layout->header.section_table_offset + 48};
  for (const wc::SectionInfo& s : layout->sections) {
    cuts.insert(s.record.offset);
    cuts.insert(s.record.offset + 1);
    cuts.insert(s.record.offset + s.record.size - 1);
    if (s.record.offset + s.record.size < bytes.size()) cuts.insert(s.record.offset + s.record.size);
  }
  for (uint64_t cut : cuts) {
    ASSERT_LT(cut, bytes.size());
    expect_named_error(std::vector<uint8_t>(bytes.begin(), bytes.begin() + cut), "cut at " + std::to_string(cut));
  }
}

TEST(ContainerCorruption, TruncationAtRandomOffsetsIsAnError) {
  const auto bytes = good();
  std::mt19937_64 rng(42);
  for (int i = 0; i < 200; ++i) {
    uint64_t cut = std::uniform_int_distribution<uint64_t>(0, bytes.size() - 1)(rng);
    expect_named_error(std::vector<uint8_t>(bytes.begin(), bytes.begin() + cut), "cut at " + std::to_string(cut));
  }
}

// Every byte of the file is covered by a checksum or the zero-padding rule,
// so with checksums on, every single-byte change must be caught.
TEST(ContainerCorruption, EverySingleByteFlipIsCaught) {
  const auto bytes = good();
  std::mt19937_64 rng(7);
  for (int i = 0; i < 400; ++i) {
    auto b = bytes;
    uint64_t at = std::uniform_int_distribution<uint64_t>(0, b.size() - 1)(rng);
    b[at] ^= static_cast<uint8_t>(std::uniform_int_distribution<int>(1, 255)(rng));
    expect_named_error(b, "flip at " + std::to_string(at));
  }
}

// With checksums skipped (as the fuzz target does), random damage reaches the
// structural checks and the section parsers: they must refuse or accept
// cleanly, and an accepted file must be internally consistent.
TEST(ContainerCorruption, RandomPayloadDamageWithoutChecksumsNeverCrashes) {
  const auto bytes = good();
  auto layout = wc::parse_layout(bytes, kName);
  ASSERT_TRUE(layout.ok());
  std::mt19937_64 rng(99);
  int refused = 0;
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    auto b = bytes;
    const auto& s = layout->sections[rng() % layout->sections.size()];
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < flips; ++k) {
      uint64_t at = s.record.offset + rng() % s.record.size;
      // Often the fields at the start of a payload, where counts and offsets
      // live, and sometimes the file header and section table.
      const uint64_t where = rng() % 8;
      if (where < 4) at = s.record.offset + rng() % std::min<uint64_t>(s.record.size, 192);
      else if (where == 4) at = rng() % (64 + 48 * layout->sections.size());
      b[at] ^= static_cast<uint8_t>(1u << (rng() % 8));
    }
    auto r = wc::parse_container(b, kName, {wc::ChecksumPolicy::Skip});
    if (!r.ok()) {
      ++refused;
      EXPECT_NE(r.error().message().find(kName), std::string::npos) << r.error().message();
      continue;
    }
    ++accepted;
    // A valid parse really is valid: every block's entries can be visited.
    if (r->coefficients) {
      const auto& k = *r->coefficients;
      for (size_t bi = 0; bi < k.block_count(); ++bi) {
        auto info = k.block(bi);
        ASSERT_LE(info.first_entry + info.entry_count, k.entry_count());
        ASSERT_LT(info.face, r->mesh.face_count());
      }
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(accepted, 0);  // flips of a float value, say, are still a valid file
}
