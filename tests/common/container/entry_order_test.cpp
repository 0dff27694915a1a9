// entry_order.h: the linear-time orders give exactly the comparison sort's
// result (both orders are total), on large blocks of small magnitudes (the
// counting sort), on large magnitudes and unsorted input (the fallback),
// and on the radix sort's two 16-bit halves.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <random>

#include "common/container/entry_order.h"

namespace wtex::container {
namespace {

std::vector<EntryRecord> random_entries(size_t n, int32_t max_magnitude, bool ascending, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<uint32_t> index(0, 0xffffffffu);
  std::uniform_int_distribution<int32_t> value(-max_magnitude, max_magnitude);
  std::vector<uint32_t> idx(n);
  for (auto& i : idx) i = index(rng);
  std::sort(idx.begin(), idx.end());
  idx.erase(std::unique(idx.begin(), idx.end()), idx.end());
  if (!ascending) std::shuffle(idx.begin(), idx.end(), rng);
  std::vector<EntryRecord> e;
  for (uint32_t i : idx) e.push_back({i, std::bit_cast<uint32_t>(value(rng))});
  return e;
}

bool stored_before(const EntryRecord& a, const EntryRecord& b) {
  const int64_t ma = std::llabs(std::bit_cast<int32_t>(a.value_bits)), mb = std::llabs(std::bit_cast<int32_t>(b.value_bits));
  return ma != mb ? ma > mb : a.index < b.index;
}

bool same(const std::vector<EntryRecord>& a, const std::vector<EntryRecord>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](const EntryRecord& x, const EntryRecord& y) {
           return x.index == y.index && x.value_bits == y.value_bits;
         });
}

TEST(EntryOrder, MagnitudeOrderEqualsTheComparisonSort) {
  for (auto [max, ascending] : {std::pair{40, true}, std::pair{65535, true}, std::pair{1 << 30, true}, std::pair{40, false}}) {
    SCOPED_TRACE(std::to_string(max) + (ascending ? " ascending" : " shuffled"));
    std::vector<EntryRecord> e = random_entries(100000, max, ascending, 7);
    std::vector<EntryRecord> want = e;
    std::sort(want.begin(), want.end(), stored_before);
    order_by_magnitude(e);
    EXPECT_TRUE(same(e, want));
  }
}

TEST(EntryOrder, IndexOrderEqualsTheComparisonSort) {
  std::vector<EntryRecord> e = random_entries(100000, 1000, false, 11);
  std::vector<EntryRecord> want = e;
  std::sort(want.begin(), want.end(), [](const EntryRecord& a, const EntryRecord& b) { return a.index < b.index; });
  order_by_index(e);
  EXPECT_TRUE(same(e, want));
}

}  // namespace
}  // namespace wtex::container
