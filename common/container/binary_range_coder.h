// An adaptive binary range coder (the carry-propagating range coder of
// LZMA, with 15-bit probabilities that mix a fast and a slow estimate): the
// entropy layer of the context-coded coefficients (docs/container.md
// §2.6.2). Each modelled decision names an AdaptiveBit, its context.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace wtex::container {

// P(bit = 0) in 1/32768, as the mean of three estimates that move 1/2, 1/16
// and 1/64 of the way to each outcome: the fast ones follow the decisions
// just made (a face's coefficients cluster), the slow one the context's
// average. On fish this codes the coefficients in 2.5% (20:1) to 8.5%
// (200:1) fewer bytes than one pair at 1/16 and 1/128 (docs/results.md,
// "Context-coded coefficients").
class AdaptiveBit {
 public:
  uint32_t p0() const;
  void update(int bit);

 private:
  uint16_t fast_ = 1u << 14, mid_ = 1u << 14, slow_ = 1u << 14;
};

class RangeEncoder {
 public:
  void encode(AdaptiveBit& context, int bit);
  // `count` (<= 32) equiprobable bits of `value`, high bit first.
  void encode_direct(uint32_t value, int count);
  // Writes the last bytes; the encoder is empty afterwards.
  std::vector<uint8_t> finish();

 private:
  void shift_low();
  void normalize();
  uint64_t low_ = 0;
  uint32_t range_ = 0xFFFFFFFFu;
  uint8_t cache_ = 0;
  uint64_t cache_size_ = 1;
  std::vector<uint8_t> out_;
};

// Reading past the end of the bytes yields zeros and marks the decoder
// overrun(); a caller checks overrun() and at_end() when it is done.
class RangeDecoder {
 public:
  explicit RangeDecoder(std::span<const uint8_t> bytes);
  int decode(AdaptiveBit& context);
  uint32_t decode_direct(int count);
  // The first byte an encoder writes is always 0.
  bool valid_start() const { return valid_start_; }
  bool overrun() const { return overrun_; }
  // Every byte was read, none past the end: what a whole stream gives.
  bool at_end() const { return !overrun_ && next_ == bytes_.size(); }

 private:
  uint8_t next_byte();
  void normalize();
  std::span<const uint8_t> bytes_;
  size_t next_ = 0;
  uint32_t range_ = 0xFFFFFFFFu;
  uint32_t code_ = 0;
  bool overrun_ = false;
  bool valid_start_ = true;
};

}  // namespace wtex::container
