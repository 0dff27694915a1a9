// Bounds-checked helpers the section parsers share: loading records from
// possibly unaligned bytes, 64-bit arithmetic that reports overflow, and the
// one check every payload array goes through before it is read.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "common/core/result.h"

namespace wtex::container {

// memcpy instead of a cast: the buffer may come from a fuzzer at any address.
template <typename T>
T load_record(const uint8_t* p) {
  static_assert(std::is_trivially_copyable_v<T>);
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

template <typename T>
void append_record(std::vector<uint8_t>& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  const auto* p = reinterpret_cast<const uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}

// a + b and a * b in 64 bits; false when the true result does not fit.
inline bool checked_add(uint64_t a, uint64_t b, uint64_t& out) { return !__builtin_add_overflow(a, b, &out); }
inline bool checked_mul(uint64_t a, uint64_t b, uint64_t& out) { return !__builtin_mul_overflow(a, b, &out); }

inline uint64_t align_up(uint64_t v, uint64_t alignment) {
  // alignment is a power of two, checked by every caller
  return (v + alignment - 1) & ~(alignment - 1);
}

// Reads the fixed header of a payload: checks that the payload holds at least
// `sizeof(T)` bytes and that its own header_bytes field (the first uint32) is
// at least sizeof(T), at most the payload and at most the header cap. A newer
// minor version may append fields after sizeof(T); they are skipped.
template <typename T>
Result<T> load_payload_header(std::span<const uint8_t> payload, const std::string& where);

// Checks that `count` elements of `stride` bytes at `offset` lie inside the
// payload, after its header, on a kArrayAlignment boundary. `what` names the
// array in the message.
Status check_array(std::span<const uint8_t> payload, uint64_t header_bytes, uint64_t offset,
                   uint64_t count, uint64_t stride, const std::string& where, const char* what);

// Zero-filled payload builder used by the serializers: arrays are appended at
// kArrayAlignment boundaries and their offsets returned.
class PayloadBuilder {
 public:
  explicit PayloadBuilder(size_t header_size) : bytes_(header_size, 0) {}
  uint64_t append(const void* data, size_t size);
  template <typename T>
  uint64_t append_array(const std::vector<T>& v) {
    return append(v.data(), v.size() * sizeof(T));
  }
  template <typename H>
  void set_header(const H& h) {
    std::memcpy(bytes_.data(), &h, sizeof(H));
  }
  std::vector<uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<uint8_t> bytes_;
};

}  // namespace wtex::container

#include "common/container/byte_io_impl.h"
