// Template bodies of byte_io.h.
#pragma once

#include "common/container/limits.h"

namespace wtex::container {

template <typename T>
Result<T> load_payload_header(std::span<const uint8_t> payload, const std::string& where) {
  if (payload.size() < sizeof(T))
    return make_error(ErrorCode::Truncated, where + ": payload is " + std::to_string(payload.size()) +
                                                " bytes, shorter than its " + std::to_string(sizeof(T)) +
                                                "-byte header");
  T h = load_record<T>(payload.data());
  uint32_t header_bytes = 0;
  std::memcpy(&header_bytes, payload.data(), sizeof(header_bytes));
  if (header_bytes < sizeof(T))
    return make_error(ErrorCode::InvalidData, where + ": header_bytes " + std::to_string(header_bytes) +
                                                  " is below the " + std::to_string(sizeof(T)) +
                                                  " bytes of this payload version");
  if (header_bytes > limits::kMaxPayloadHeaderBytes)
    return make_error(ErrorCode::LimitExceeded, where + ": header_bytes " + std::to_string(header_bytes) +
                                                    " is above the limit of " +
                                                    std::to_string(limits::kMaxPayloadHeaderBytes));
  if (header_bytes > payload.size())
    return make_error(ErrorCode::Truncated, where + ": header_bytes " + std::to_string(header_bytes) +
                                                " is past the end of the " + std::to_string(payload.size()) +
                                                "-byte payload");
  return h;
}

}  // namespace wtex::container
