#include "common/container/byte_io.h"

#include "common/container/format.h"

namespace wtex::container {

Status check_array(std::span<const uint8_t> payload, uint64_t header_bytes, uint64_t offset,
                   uint64_t count, uint64_t stride, const std::string& where, const char* what) {
  uint64_t bytes = 0;
  uint64_t end = 0;
  if (!checked_mul(count, stride, bytes) || !checked_add(offset, bytes, end))
    return make_error(ErrorCode::OutOfBounds, where + ": " + what + " at offset " + std::to_string(offset) +
                                                  " with " + std::to_string(count) +
                                                  " elements overflows 64 bits");
  if (offset % kArrayAlignment != 0)
    return make_error(ErrorCode::InvalidData, where + ": " + what + " offset " + std::to_string(offset) +
                                                  " is not a multiple of " + std::to_string(kArrayAlignment));
  if (offset < header_bytes)
    return make_error(ErrorCode::OutOfBounds, where + ": " + what + " offset " + std::to_string(offset) +
                                                  " overlaps the " + std::to_string(header_bytes) +
                                                  "-byte payload header");
  if (end > payload.size())
    return make_error(ErrorCode::OutOfBounds, where + ": " + what + " [" + std::to_string(offset) + ", " +
                                                  std::to_string(end) + ") is past the end of the " +
                                                  std::to_string(payload.size()) + "-byte payload");
  return ok_status();
}

uint64_t PayloadBuilder::append(const void* data, size_t size) {
  bytes_.resize(align_up(bytes_.size(), kArrayAlignment), 0);
  uint64_t offset = bytes_.size();
  const auto* p = static_cast<const uint8_t*>(data);
  if (size > 0) bytes_.insert(bytes_.end(), p, p + size);
  return offset;
}

}  // namespace wtex::container
