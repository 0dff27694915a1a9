// The structural layer of the reader: header, section table, bounds,
// alignment, overlap and checksums, with no knowledge of section payloads.
// wtex-inspect uses it to list sections even when one of them is damaged.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/container/format.h"
#include "common/core/result.h"

namespace wtex::container {

enum class ChecksumPolicy {
  Verify,  // any mismatch is a ChecksumMismatch error (the default)
  Report,  // header and table are verified; payload results go to SectionInfo::checksum_ok
  Skip,    // no checksum is computed at all, so fuzzers reach every later check
};

struct SectionInfo {
  SectionRecord record;
  std::span<const uint8_t> payload;  // into the parsed buffer
  bool checksum_checked = false;
  bool checksum_ok = false;
};

struct ContainerLayout {
  FileHeader header{};
  std::vector<SectionInfo> sections;  // in table order

  // First section of a type, or nullptr.
  const SectionInfo* find(SectionType type) const;
};

// `name` (usually the file path) starts every error message.
Result<ContainerLayout> parse_layout(std::span<const uint8_t> bytes, const std::string& name,
                                     ChecksumPolicy policy = ChecksumPolicy::Verify);

// "name: section mesh (#2)" — the prefix of messages about one section.
std::string section_context(const std::string& name, size_t index, uint32_t type);

}  // namespace wtex::container
