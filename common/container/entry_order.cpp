#include "common/container/entry_order.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace wtex::container {

namespace {

int64_t magnitude(const EntryRecord& e) { return std::llabs(std::bit_cast<int32_t>(e.value_bits)); }

bool stored_before(const EntryRecord& a, const EntryRecord& b) {
  const int64_t ma = magnitude(a), mb = magnitude(b);
  return ma != mb ? ma > mb : a.index < b.index;
}

constexpr int64_t kCountingLimit = 1 << 16;

}  // namespace

void order_by_magnitude(std::span<EntryRecord> entries) {
  if (entries.size() < 4096) {
    std::sort(entries.begin(), entries.end(), stored_before);
    return;
  }
  // The counting sort below keeps the input order among equal magnitudes,
  // which must be ascending index.
  if (!std::is_sorted(entries.begin(), entries.end(),
                      [](const EntryRecord& a, const EntryRecord& b) { return a.index < b.index; }))
    order_by_index(entries);
  // The few magnitudes at or above the counting range are compared; they
  // all come before the rest.
  std::vector<EntryRecord> large;
  int64_t top = 0;
  for (const EntryRecord& e : entries) {
    const int64_t m = magnitude(e);
    if (m >= kCountingLimit) large.push_back(e);
    else top = std::max(top, m);
  }
  std::sort(large.begin(), large.end(), stored_before);
  // Stable counting sort of the others, largest magnitude first: equal
  // magnitudes keep their ascending index order.
  std::vector<size_t> start(static_cast<size_t>(top) + 2, 0);
  for (const EntryRecord& e : entries)
    if (magnitude(e) < kCountingLimit) ++start[static_cast<size_t>(top - magnitude(e)) + 1];
  for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<EntryRecord> out(entries.size());
  std::copy(large.begin(), large.end(), out.begin());
  const size_t base = large.size();
  for (const EntryRecord& e : entries)
    if (magnitude(e) < kCountingLimit) out[base + start[static_cast<size_t>(top - magnitude(e))]++] = e;
  std::copy(out.begin(), out.end(), entries.begin());
}

void order_by_index(std::span<EntryRecord> entries) {
  if (entries.size() < 4096) {
    std::sort(entries.begin(), entries.end(), [](const EntryRecord& a, const EntryRecord& b) { return a.index < b.index; });
    return;
  }
  // LSD radix on the low, then the high 16 bits; each pass is stable.
  std::vector<EntryRecord> tmp(entries.size());
  std::span<EntryRecord> from = entries, to = tmp;
  for (int shift : {0, 16}) {
    std::vector<size_t> start((1u << 16) + 1, 0);
    for (const EntryRecord& e : from) ++start[((e.index >> shift) & 0xffffu) + 1];
    for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    for (const EntryRecord& e : from) to[start[(e.index >> shift) & 0xffffu]++] = e;
    std::swap(from, to);
  }
  // Two passes: the result is back in `entries`.
}

bool strictly_ascending_index(std::span<const EntryRecord> entries) {
  return std::adjacent_find(entries.begin(), entries.end(), [](const EntryRecord& a, const EntryRecord& b) {
           return a.index >= b.index;
         }) == entries.end();
}

}  // namespace wtex::container
