// The one checksum of the format: XXH3-64 (seed 0) from libxxhash. Fast
// enough (>10 GB/s) that the reader always verifies every section.
#pragma once

#include <cstdint>
#include <span>

namespace wtex::container {

uint64_t checksum64(std::span<const uint8_t> bytes);

}  // namespace wtex::container
