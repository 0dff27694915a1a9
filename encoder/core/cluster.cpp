#include "encoder/core/cluster.h"

#include <algorithm>

namespace wtex::encoder {

std::vector<FaceShare> share_faces(const std::vector<uint64_t>& weights, int ranks) {
  const size_t faces = weights.size();
  const size_t n = static_cast<size_t>(std::max(1, ranks));
  std::vector<FaceShare> shares(n);
  uint64_t total = 0;
  for (uint64_t w : weights) total += w;
  // Cut points in groups: rank r ends at the first group boundary where the
  // running weight reaches (r + 1) / n of the total.
  size_t face = 0;
  uint64_t running = 0;
  for (size_t r = 0; r < n; ++r) {
    shares[r].first = face;
    if (r + 1 == n) {
      face = faces;
    } else {
      // total · (r + 1) / n without overflow for any realistic total (< 2^58).
      const uint64_t goal = total / n * (r + 1) + total % n * (r + 1) / n;
      while (face < faces && running < goal) {
        const size_t end = std::min(faces, face + kShareGroupFaces);
        for (; face < end; ++face) running += weights[face];
      }
    }
    shares[r].last = face;
  }
  return shares;
}

Result<std::vector<uint64_t>> allreduce_sum(const Cluster& cluster, const std::vector<uint64_t>& mine,
                                            std::string_view what) {
  auto all = allgather_values(cluster, mine, what);
  if (!all.ok()) return all.error();
  const size_t n = mine.size();
  if (all->size() != n * static_cast<size_t>(cluster.size()))
    return make_error(ErrorCode::InvalidData, "the processes sent vectors of different lengths to a sum");
  std::vector<uint64_t> sum(n, 0);
  for (size_t i = 0; i < all->size(); ++i) sum[i % n] += (*all)[i];
  return sum;
}

}  // namespace wtex::encoder
