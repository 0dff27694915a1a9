// The two orders a block's entries take (docs/container.md §2.6): stored,
// by descending |value| with ties by ascending index, and ascending index
// (the compact stream's delta coding). Both are total orders (a block's
// indices are distinct), so any correct sort gives the same entries; these
// are linear-time for the common cases, since a texel session's one block
// holds tens of millions of entries and is sorted on every size-search build.
#pragma once

#include <span>

#include "common/container/format.h"

namespace wtex::container {

// Entries whose value_bits are int32: linear in the entries below |value|
// 2^16 (a radix sort by index when needed, then a stable counting sort by
// magnitude) and a comparison sort of the few above.
void order_by_magnitude(std::span<EntryRecord> entries);

// Ascending index, by a two-pass radix sort.
void order_by_index(std::span<EntryRecord> entries);

// True when every index is above the one before it (the order
// order_by_index gives, with no position repeated).
bool strictly_ascending_index(std::span<const EntryRecord> entries);

}  // namespace wtex::container
