#include "common/container/container_layout.h"

#include <algorithm>
#include <cstring>

#include "common/container/byte_io.h"
#include "common/container/checksum.h"
#include "common/container/limits.h"

namespace wtex::container {

namespace {

Error fail(ErrorCode code, const std::string& name, const std::string& what) {
  return make_error(code, name + ": " + what);
}

std::string n2s(uint64_t v) { return std::to_string(v); }

bool is_known_type(uint32_t type) {
  return type >= static_cast<uint32_t>(SectionType::Metadata) && type <= static_cast<uint32_t>(SectionType::Jpeg2000);
}

uint64_t header_checksum_of(std::span<const uint8_t> bytes, uint32_t header_size) {
  // The checksum covers the whole header with its own field zeroed.
  std::vector<uint8_t> copy(bytes.begin(), bytes.begin() + header_size);
  std::memset(copy.data() + offsetof(FileHeader, header_checksum), 0, sizeof(uint64_t));
  return checksum64(copy);
}

Result<FileHeader> parse_header(std::span<const uint8_t> bytes, const std::string& name, ChecksumPolicy policy) {
  if (bytes.empty()) return fail(ErrorCode::Truncated, name, "file is empty");
  // A prefix of the magic is a truncated container, anything else is not one.
  const size_t magic_bytes = std::min(bytes.size(), sizeof(kMagic));
  if (std::memcmp(bytes.data(), kMagic, magic_bytes) != 0)
    return fail(ErrorCode::BadMagic, name, "not a .wtex container (bad magic bytes)");
  if (bytes.size() < sizeof(FileHeader))
    return fail(ErrorCode::Truncated, name,
                "file is " + n2s(bytes.size()) + " bytes, shorter than the " + n2s(sizeof(FileHeader)) + "-byte header");
  FileHeader h = load_record<FileHeader>(bytes.data());
  // The major version decides the meaning of everything after it: check it
  // before trusting any other field.
  if (h.major != kMajorVersion)
    return fail(ErrorCode::UnsupportedVersion, name,
                "container version " + n2s(h.major) + "." + n2s(h.minor) + " is not readable by this build (major " +
                    n2s(kMajorVersion) + ")");
  if (h.header_size < sizeof(FileHeader) || h.header_size > limits::kMaxHeaderBytes)
    return fail(ErrorCode::InvalidData, name, "header size " + n2s(h.header_size) + " is not in 64.." +
                                                  n2s(limits::kMaxHeaderBytes));
  if (bytes.size() < h.header_size)
    return fail(ErrorCode::Truncated, name,
                "file is " + n2s(bytes.size()) + " bytes, shorter than its " + n2s(h.header_size) + "-byte header");
  if (policy != ChecksumPolicy::Skip && header_checksum_of(bytes, h.header_size) != h.header_checksum)
    return fail(ErrorCode::ChecksumMismatch, name, "header checksum does not match");
  if ((h.flags & kRequiredHeaderFlagsMask) != 0)
    return fail(ErrorCode::Unsupported, name, "header has required flags this build does not know: " + n2s(h.flags));
  if (bytes.size() < h.file_size)
    return fail(ErrorCode::Truncated, name,
                "file is " + n2s(bytes.size()) + " bytes but its header declares " + n2s(h.file_size));
  if (bytes.size() > h.file_size)
    return fail(ErrorCode::InvalidData, name,
                "file is " + n2s(bytes.size()) + " bytes but its header declares " + n2s(h.file_size) +
                    " (trailing bytes)");
  if (h.alignment < limits::kMinAlignment || h.alignment > limits::kMaxAlignment || !std::has_single_bit(h.alignment))
    return fail(ErrorCode::InvalidData, name, "alignment " + n2s(h.alignment) + " is not a power of two in " +
                                                  n2s(limits::kMinAlignment) + ".." + n2s(limits::kMaxAlignment));
  if (h.section_count > limits::kMaxSections)
    return fail(ErrorCode::LimitExceeded, name,
                n2s(h.section_count) + " sections, above the limit of " + n2s(limits::kMaxSections));
  if (h.section_record_size < sizeof(SectionRecord) || h.section_record_size > limits::kMaxSectionRecordBytes ||
      h.section_record_size % 8 != 0)
    return fail(ErrorCode::InvalidData, name, "section record size " + n2s(h.section_record_size) +
                                                  " is not a multiple of 8 in 48.." +
                                                  n2s(limits::kMaxSectionRecordBytes));
  return h;
}

}  // namespace

std::string section_context(const std::string& name, size_t index, uint32_t type) {
  return name + ": section " + section_type_name(type) + " (#" + std::to_string(index) + ")";
}

const SectionInfo* ContainerLayout::find(SectionType type) const {
  for (const SectionInfo& s : sections)
    if (s.record.type == static_cast<uint32_t>(type)) return &s;
  return nullptr;
}

Result<ContainerLayout> parse_layout(std::span<const uint8_t> bytes, const std::string& name, ChecksumPolicy policy) {
  auto hr = parse_header(bytes, name, policy);
  if (!hr) return hr.error();
  ContainerLayout layout;
  layout.header = *hr;
  const FileHeader& h = layout.header;

  // Section table: counts are capped, so these products cannot overflow, but
  // the sums still go through checked arithmetic.
  const uint64_t table_bytes = uint64_t{h.section_count} * h.section_record_size;
  uint64_t table_end = 0;
  if (!checked_add(h.section_table_offset, table_bytes, table_end))
    return fail(ErrorCode::OutOfBounds, name, "section table offset + size overflows 64 bits");
  if (h.section_table_offset < h.header_size || h.section_table_offset % 8 != 0)
    return fail(ErrorCode::OutOfBounds, name, "section table offset " + n2s(h.section_table_offset) +
                                                  " overlaps the header or is not 8-byte aligned");
  if (table_end > bytes.size())
    return fail(ErrorCode::Truncated, name, "section table ends at " + n2s(table_end) +
                                                ", past the end of the file at " + n2s(bytes.size()));
  if (policy != ChecksumPolicy::Skip && checksum64(bytes.subspan(h.section_table_offset, table_bytes)) != h.table_checksum)
    return fail(ErrorCode::ChecksumMismatch, name, "section table checksum does not match");

  for (uint32_t i = 0; i < h.section_count; ++i) {
    SectionInfo s;
    s.record = load_record<SectionRecord>(bytes.data() + h.section_table_offset + uint64_t{i} * h.section_record_size);
    const SectionRecord& r = s.record;
    const std::string where = section_context(name, i, r.type);
    uint64_t end = 0;
    if (!checked_add(r.offset, r.size, end))
      return fail(ErrorCode::OutOfBounds, where, "offset " + n2s(r.offset) + " + size " + n2s(r.size) + " overflows 64 bits");
    if (end > bytes.size())
      return fail(ErrorCode::OutOfBounds, where, "bytes [" + n2s(r.offset) + ", " + n2s(end) +
                                                     ") lie past the end of the file at " + n2s(bytes.size()));
    if (r.offset < table_end)
      return fail(ErrorCode::OutOfBounds, where, "offset " + n2s(r.offset) + " overlaps the header or section table");
    if (r.offset % h.alignment != 0)
      return fail(ErrorCode::InvalidData, where, "offset " + n2s(r.offset) + " is not a multiple of the alignment " +
                                                     n2s(h.alignment));
    if (!is_known_type(r.type) && (r.flags & kSectionFlagRequired))
      return fail(ErrorCode::Unsupported, where, "unknown section type " + n2s(r.type) + " is marked required");
    if (is_known_type(r.type) && layout.find(static_cast<SectionType>(r.type)) != nullptr)
      return fail(ErrorCode::InvalidData, where, "a second section of this type");
    s.payload = bytes.subspan(r.offset, r.size);
    layout.sections.push_back(s);
  }

  // No two sections share bytes, and every byte between them is zero, so
  // every byte of the file is covered by some check.
  std::vector<size_t> order(layout.sections.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return layout.sections[a].record.offset < layout.sections[b].record.offset;
  });
  for (uint64_t b = h.header_size; b < h.section_table_offset; ++b)
    if (bytes[b] != 0) return fail(ErrorCode::InvalidData, name, "non-zero padding byte at offset " + n2s(b));
  uint64_t cursor = table_end;
  for (size_t k = 0; k < order.size(); ++k) {
    const SectionRecord& r = layout.sections[order[k]].record;
    if (r.offset < cursor)
      return fail(ErrorCode::InvalidData, section_context(name, order[k], r.type),
                  "overlaps section #" + n2s(order[k - 1]));
    for (uint64_t b = cursor; b < r.offset; ++b)
      if (bytes[b] != 0)
        return fail(ErrorCode::InvalidData, name, "non-zero padding byte at offset " + n2s(b));
    cursor = r.offset + r.size;
  }
  for (uint64_t b = cursor; b < bytes.size(); ++b)
    if (bytes[b] != 0) return fail(ErrorCode::InvalidData, name, "non-zero padding byte at offset " + n2s(b));

  if (policy != ChecksumPolicy::Skip) {
    for (size_t i = 0; i < layout.sections.size(); ++i) {
      SectionInfo& s = layout.sections[i];
      s.checksum_checked = true;
      s.checksum_ok = checksum64(s.payload) == s.record.checksum;
      if (!s.checksum_ok && policy == ChecksumPolicy::Verify)
        return fail(ErrorCode::ChecksumMismatch, section_context(name, i, s.record.type),
                    "payload checksum does not match");
    }
  }
  return layout;
}

}  // namespace wtex::container
