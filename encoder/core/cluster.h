// The processes of one encode (MPI ranks, docs/scale.md), as the encoder's
// stages see them. Each process samples and passes over its own contiguous
// share of the faces; every per-face result that a global step needs is
// gathered to every process in face order, so each process takes the same
// global decisions (the lobe fit, the byte split, the threshold) on the same
// data, in the same order of floating-point operations as one process
// would. That is what makes the container byte-identical whatever the
// number of processes.
//
// Every collective is an allgather, and every process calls the same
// sequence of them. Each names what it gathers: processes that reach
// different collectives (a bug that made their decisions differ) get an
// error from it instead of waiting for each other forever. A process that
// fails calls fail(): the others learn of it in the collective they are
// waiting in (or reach next), and every process returns the lowest failing
// rank's error from it.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "common/core/result.h"

namespace wtex::encoder {

// What the collectives of one process cost (docs/scale.md).
struct CollectiveStats {
  uint64_t calls = 0;
  uint64_t bytes_sent = 0, bytes_received = 0;  // payloads, headers excluded
  double seconds = 0;  // inside the collectives, waiting for slower processes included
};

class Cluster {
 public:
  virtual ~Cluster() = default;
  virtual CollectiveStats stats() const { return {}; }
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Every process's bytes, in rank order, on every process; the error of the
  // lowest failing rank when any process called fail() instead.
  virtual Result<std::vector<std::vector<uint8_t>>> allgather(const std::vector<uint8_t>& mine,
                                                              std::string_view what) const = 0;
  // This process's share of a collective, when it failed: the others return
  // `why` (prefixed with this rank) from their collective. Returns the error
  // every process agreed on.
  virtual Error fail(const Error& why) const = 0;
  // Whether an error came from a collective (every process has it already):
  // the caller must not call fail() for it.
  virtual bool agreed(const Error& e) const = 0;
};

// One process: the collectives return its own bytes.
class SingleProcess final : public Cluster {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  Result<std::vector<std::vector<uint8_t>>> allgather(const std::vector<uint8_t>& mine,
                                                      std::string_view) const override {
    return std::vector<std::vector<uint8_t>>{mine};
  }
  Error fail(const Error& why) const override { return why; }
  bool agreed(const Error&) const override { return false; }
};

// The faces [first, last) a process samples and passes over.
struct FaceShare {
  size_t first = 0, last = 0;
  bool owns(size_t face) const { return face >= first && face < last; }
  size_t count() const { return last - first; }
};

// Shares are whole groups of this many faces (except the last), so that
// per-group sums (histogram_pass) are the same for every process count.
inline constexpr size_t kShareGroupFaces = 256;

// Contiguous shares of `weights.size()` faces for `ranks` processes, cut at
// group boundaries where the running weight passes r / ranks of the total.
std::vector<FaceShare> share_faces(const std::vector<uint64_t>& weights, int ranks);

// The trivially copyable elements of every process, concatenated in rank
// order.
template <typename T>
Result<std::vector<T>> allgather_values(const Cluster& cluster, const std::vector<T>& mine, std::string_view what) {
  static_assert(std::is_trivially_copyable_v<T>);
  std::vector<uint8_t> bytes(mine.size() * sizeof(T));
  if (!bytes.empty()) std::memcpy(bytes.data(), mine.data(), bytes.size());
  auto all = cluster.allgather(bytes, what);
  if (!all.ok()) return all.error();
  std::vector<T> out;
  for (const auto& part : all.value()) {
    if (part.size() % sizeof(T) != 0)
      return make_error(ErrorCode::InvalidData, "a process sent " + std::to_string(part.size()) +
                                                    " bytes, not a whole number of elements");
    const size_t n = part.size() / sizeof(T);
    const size_t at = out.size();
    out.resize(at + n);
    if (n > 0) std::memcpy(out.data() + at, part.data(), part.size());
  }
  return out;
}

// Element-wise sums of equal-length integer vectors (exact in any order).
Result<std::vector<uint64_t>> allreduce_sum(const Cluster& cluster, const std::vector<uint64_t>& mine,
                                            std::string_view what);

}  // namespace wtex::encoder
