#include "encoder/core/pass_gathering.h"

#include <cstring>
#include <string>
#include <type_traits>

namespace wtex::encoder {

namespace {

// Bytes out and back in the order they were written; a reader past the end
// is an error, not a crash (the bytes come from another process).
class ByteWriter {
 public:
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(&v, sizeof(T));
  }
  template <typename T>
  void put_vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<uint64_t>(v.size());
    append(v.data(), v.size() * sizeof(T));
  }
  void append(const void* p, size_t n) {
    if (n == 0) return;
    const size_t at = bytes.size();
    bytes.resize(at + n);
    std::memcpy(bytes.data() + at, p, n);
  }
  std::vector<uint8_t> bytes;
};

class ByteReader {
 public:
  explicit ByteReader(const std::vector<uint8_t>& b) : bytes_(b) {}
  template <typename T>
  bool get(T& v) {
    if (bytes_.size() - at_ < sizeof(T)) return false;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  template <typename T>
  bool get_vector(std::vector<T>& v) {
    uint64_t n = 0;
    if (!get(n) || n > (bytes_.size() - at_) / sizeof(T)) return false;
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return true;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  const std::vector<uint8_t>& bytes_;
  size_t at_ = 0;
};

Error malformed(const std::string& what) {
  return make_error(ErrorCode::InvalidData, "a process sent malformed " + what);
}

}  // namespace

Result<std::vector<wavelet::MagnitudeHistogram>> gather_histograms(const Cluster& cluster,
                                                                   const std::vector<wavelet::MagnitudeHistogram>& mine) {
  // Only the nonzero bins travel: a group's 4,096 bins are mostly empty.
  ByteWriter w;
  w.put<uint64_t>(mine.size());
  for (const auto& h : mine) {
    uint32_t nonzero = 0;
    for (int b = 0; b < wavelet::MagnitudeHistogram::kBins; ++b) nonzero += h.count(b) > 0 || h.energy(b) != 0;
    w.put(nonzero);
    for (int b = 0; b < wavelet::MagnitudeHistogram::kBins; ++b)
      if (h.count(b) > 0 || h.energy(b) != 0) {
        w.put<int32_t>(b);
        w.put<uint64_t>(h.count(b));
        w.put<double>(h.energy(b));
      }
  }
  auto all = cluster.allgather(w.bytes, "histograms");
  if (!all.ok()) return all.error();
  std::vector<wavelet::MagnitudeHistogram> groups;
  for (const auto& part : all.value()) {
    ByteReader r(part);
    uint64_t n = 0;
    if (!r.get(n)) return malformed("histograms");
    for (uint64_t g = 0; g < n; ++g) {
      wavelet::MagnitudeHistogram h;
      uint32_t nonzero = 0;
      if (!r.get(nonzero)) return malformed("histograms");
      for (uint32_t i = 0; i < nonzero; ++i) {
        int32_t bin = 0;
        uint64_t count = 0;
        double energy = 0;
        if (!r.get(bin) || !r.get(count) || !r.get(energy) || bin < 0 || bin >= wavelet::MagnitudeHistogram::kBins)
          return malformed("histograms");
        h.add_bin(bin, count, energy);
      }
      groups.push_back(std::move(h));
    }
    if (!r.done()) return malformed("histograms");
  }
  return groups;
}

Status gather_applied(const Cluster& cluster, const FaceShare& share, std::vector<FaceErrors>& per_face,
                      std::vector<container::CoefficientBlock>& blocks) {
  ByteWriter w;
  w.put<uint64_t>(share.first);
  w.put<uint64_t>(share.last);
  for (size_t f = share.first; f < share.last; ++f) {
    w.put(per_face[f]);
    for (size_t c = 0; c < 3; ++c) {
      const container::CoefficientBlock& b = blocks[f * 3 + c];
      w.put(b.scale);
      w.put_vector(b.indices);
      w.put_vector(b.values);
      w.put_vector(b.quantized);
    }
  }
  auto all = cluster.allgather(w.bytes, "kept entries");
  if (!all.ok()) return all.error();
  for (size_t r = 0; r < all->size(); ++r) {
    if (static_cast<int>(r) == cluster.rank()) continue;  // its own faces are already in place
    ByteReader in((*all)[r]);
    uint64_t first = 0, last = 0;
    if (!in.get(first) || !in.get(last) || first > last || last > per_face.size()) return malformed("entries");
    for (size_t f = first; f < last; ++f) {
      if (!in.get(per_face[f])) return malformed("entries");
      for (uint32_t c = 0; c < 3; ++c) {
        container::CoefficientBlock& b = blocks[f * 3 + c];
        b.face = static_cast<uint32_t>(f);
        b.channel = c;
        if (!in.get(b.scale) || !in.get_vector(b.indices) || !in.get_vector(b.values) || !in.get_vector(b.quantized))
          return malformed("entries");
      }
    }
    if (!in.done()) return malformed("entries");
  }
  return ok_status();
}

}  // namespace wtex::encoder
