#include "common/container/binary_range_coder.h"

namespace wtex::container {

namespace {

constexpr int kProbabilityBits = 15;
constexpr uint32_t kOne = 1u << kProbabilityBits;
constexpr uint32_t kTop = 1u << 24;  // below it the range has lost a byte of precision
// Clamped away from 0 and 1 so that either outcome keeps a nonzero range:
// bound = (range >> 15) · p0 lies strictly inside (0, range) when range >= 2^24.
constexpr uint32_t kMinP = 31, kMaxP = kOne - 31;

}  // namespace

uint32_t AdaptiveBit::p0() const {
  const uint32_t p = (uint32_t{fast_} + mid_ + slow_) / 3;
  return p < kMinP ? kMinP : p > kMaxP ? kMaxP : p;
}

void AdaptiveBit::update(int bit) {
  if (bit) {
    fast_ = static_cast<uint16_t>(fast_ - (fast_ >> 1));
    mid_ = static_cast<uint16_t>(mid_ - (mid_ >> 4));
    slow_ = static_cast<uint16_t>(slow_ - (slow_ >> 6));
  } else {
    fast_ = static_cast<uint16_t>(fast_ + ((kOne - fast_) >> 1));
    mid_ = static_cast<uint16_t>(mid_ + ((kOne - mid_) >> 4));
    slow_ = static_cast<uint16_t>(slow_ + ((kOne - slow_) >> 6));
  }
}

// ----------------------------------------------------------------- encoder

void RangeEncoder::shift_low() {
  // A byte is final once no carry can reach it: low's top byte is below
  // 0xFF, or the carry has already happened.
  if (static_cast<uint32_t>(low_) < 0xFF000000u || (low_ >> 32) != 0) {
    const uint8_t carry = static_cast<uint8_t>(low_ >> 32);
    uint8_t pending = cache_;
    do {
      out_.push_back(static_cast<uint8_t>(pending + carry));
      pending = 0xFF;
    } while (--cache_size_ != 0);
    cache_ = static_cast<uint8_t>(low_ >> 24);
  }
  ++cache_size_;
  low_ = (low_ & 0x00FFFFFFu) << 8;
}

void RangeEncoder::normalize() {
  while (range_ < kTop) {
    range_ <<= 8;
    shift_low();
  }
}

void RangeEncoder::encode(AdaptiveBit& context, int bit) {
  const uint32_t bound = (range_ >> kProbabilityBits) * context.p0();
  if (bit) {
    low_ += bound;
    range_ -= bound;
  } else {
    range_ = bound;
  }
  context.update(bit);
  normalize();
}

void RangeEncoder::encode_direct(uint32_t value, int count) {
  for (int i = count - 1; i >= 0; --i) {
    range_ >>= 1;
    if ((value >> i) & 1u) low_ += range_;
    normalize();
  }
}

std::vector<uint8_t> RangeEncoder::finish() {
  for (int i = 0; i < 5; ++i) shift_low();
  std::vector<uint8_t> out = std::move(out_);
  *this = RangeEncoder{};
  return out;
}

// ----------------------------------------------------------------- decoder

RangeDecoder::RangeDecoder(std::span<const uint8_t> bytes) : bytes_(bytes) {
  valid_start_ = next_byte() == 0;
  for (int i = 0; i < 4; ++i) code_ = (code_ << 8) | next_byte();
}

uint8_t RangeDecoder::next_byte() {
  if (next_ < bytes_.size()) return bytes_[next_++];
  overrun_ = true;
  return 0;
}

void RangeDecoder::normalize() {
  while (range_ < kTop) {
    range_ <<= 8;
    code_ = (code_ << 8) | next_byte();
  }
}

int RangeDecoder::decode(AdaptiveBit& context) {
  const uint32_t bound = (range_ >> kProbabilityBits) * context.p0();
  int bit = 0;
  if (code_ < bound) {
    range_ = bound;
  } else {
    code_ -= bound;
    range_ -= bound;
    bit = 1;
  }
  context.update(bit);
  normalize();
  return bit;
}

uint32_t RangeDecoder::decode_direct(int count) {
  uint32_t value = 0;
  for (int i = 0; i < count; ++i) {
    range_ >>= 1;
    // A corrupt stream can leave code above the range; reading it as a 1
    // and subtracting keeps the arithmetic defined (the checks after
    // decoding refuse such a stream).
    const uint32_t bit = code_ >= range_ ? 1u : 0u;
    if (bit) code_ -= range_;
    value = (value << 1) | bit;
    normalize();
  }
  return value;
}

}  // namespace wtex::container
