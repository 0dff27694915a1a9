// One zstd frame in, one zstd frame out: the entropy coder of the compact
// encodings (docs/container.md, "compact coefficients", "coded albedo").
// Decompression takes the size the payload header declared, which the caller
// has already checked against its cap, so a hostile frame cannot make the
// reader allocate more than that.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::container {

Result<std::vector<uint8_t>> zstd_compress(std::span<const uint8_t> raw, int level);

// Truncated when the frame is cut short, InvalidData when it is corrupt or
// does not decompress to exactly `declared_size` bytes. `where` starts the message.
Result<std::vector<uint8_t>> zstd_decompress(std::span<const uint8_t> frame, uint64_t declared_size,
                                             const std::string& where);

}  // namespace wtex::container
