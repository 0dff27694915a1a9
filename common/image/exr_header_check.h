// A pre-check of an OpenEXR file's headers, run before OpenEXR sees the
// file: OpenEXR's InputFile allocates line and tile buffers sized by the
// data window while it opens, so a hostile window must be refused first.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "common/core/result.h"

namespace wtex {

// Largest header block scanned (headers with previews run to tens of KiB).
inline constexpr uint64_t kMaxExrHeaderBytes = 1ull << 20;
// Largest ratio of decoded float32 bytes to file bytes accepted. Deflate
// (ZIP, ZIPS, PXR24) cannot beat 1032:1, half -> float doubles that; RLE,
// PIZ and B44 stay far below. Only a near-constant DWAA/DWAB image can go
// above, and such a file is refused with this limit named.
inline constexpr uint64_t kMaxExrExpansion = 4096;

// `head` is the start of the file (up to kMaxExrHeaderBytes of it). Walks
// every part's attribute list and checks each dataWindow (64-bit arithmetic)
// against kMaxImageDimension per side and kMaxImagePixels. Errors name
// `name`: BadMagic, Truncated (the headers run past `head`), InvalidData (a
// malformed attribute), LimitExceeded. Files the walk cannot judge are left
// to OpenEXR.
Status check_exr_headers(std::string_view head, const std::string& name);

}  // namespace wtex
