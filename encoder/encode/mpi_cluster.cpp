#include "encoder/encode/mpi_cluster.h"

#include <mpi.h>

#include <chrono>
#include <climits>
#include <cstdlib>

namespace wtex::encoder {

namespace {

struct Header {
  int64_t bytes = 0;
  int32_t failed = 0;
  int32_t code = 0;  // ErrorCode of a failure
  uint64_t what = 0;  // FNV-1a of the collective's name: all must match
};

uint64_t name_hash(std::string_view s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

}  // namespace

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

Result<std::unique_ptr<MpiCluster>> MpiCluster::start(int* argc, char*** argv) {
  if (MPI_Init(argc, argv) != MPI_SUCCESS) return make_error(ErrorCode::Unsupported, "MPI_Init failed");
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return std::unique_ptr<MpiCluster>(new MpiCluster(rank, size));
}

MpiCluster::~MpiCluster() { MPI_Finalize(); }

Result<std::vector<std::vector<uint8_t>>> MpiCluster::exchange(const std::vector<uint8_t>& payload,
                                                               std::string_view what, const Error* failure) const {
  const std::string message = failure ? failure->detail() : std::string();
  const uint8_t* mine = failure ? reinterpret_cast<const uint8_t*>(message.data()) : payload.data();
  const size_t mine_bytes = failure ? message.size() : payload.size();
  Header h;
  h.bytes = static_cast<int64_t>(mine_bytes);
  h.failed = failure ? 1 : 0;
  h.code = failure ? static_cast<int32_t>(failure->code()) : 0;
  h.what = name_hash(what);
  std::vector<Header> all(static_cast<size_t>(size_));
  MPI_Allgather(&h, sizeof h, MPI_BYTE, all.data(), sizeof h, MPI_BYTE, MPI_COMM_WORLD);
  bool any_failed = false, diverged = false;
  for (const Header& o : all) {
    any_failed = any_failed || o.failed;
    diverged = diverged || o.what != all[0].what;
  }
  // Every process sees the same headers, so all refuse together. (A failure
  // is reported whatever collective the others were in.)
  if (diverged && !any_failed) {
    const Error e = make_error(ErrorCode::InvalidData, "the processes reached different collectives (rank " +
                                                           std::to_string(rank_) + " was gathering the " +
                                                           std::string(what) + "): their decisions differ");
    agreed_ = e.message();
    return e;
  }
  // When any process failed, only the failures' messages travel.
  std::vector<int> counts(all.size()), displs(all.size());
  int64_t total = 0;
  for (size_t r = 0; r < all.size(); ++r) {
    const int64_t n = any_failed && !all[r].failed ? 0 : all[r].bytes;
    counts[r] = static_cast<int>(std::min<int64_t>(n, INT_MAX));
    displs[r] = static_cast<int>(std::min<int64_t>(total, INT_MAX));
    total += n;
  }
  // MPI counts are int; as above, all refuse together.
  if (total > INT_MAX) {
    const Error e = make_error(ErrorCode::LimitExceeded,
                               "a collective of " + std::to_string(total) + " bytes exceeds MPI's 2 GiB per call");
    agreed_ = e.message();
    return e;
  }
  std::vector<uint8_t> gathered(static_cast<size_t>(total));
  const int send = any_failed && !failure ? 0 : static_cast<int>(mine_bytes);
  MPI_Allgatherv(mine, send, MPI_BYTE, gathered.data(), counts.data(), displs.data(), MPI_BYTE, MPI_COMM_WORLD);
  if (any_failed) {
    size_t r = 0;
    while (!all[r].failed) ++r;  // one failed: any_failed
    const auto* at = gathered.data() + displs[r];
    const Error e = make_error(static_cast<ErrorCode>(all[r].code),
                               "rank " + std::to_string(r) + ": " + std::string(reinterpret_cast<const char*>(at),
                                                                                 static_cast<size_t>(counts[r])));
    agreed_ = e.message();
    return e;
  }
  std::vector<std::vector<uint8_t>> parts(all.size());
  for (size_t r = 0; r < all.size(); ++r)
    parts[r].assign(gathered.begin() + displs[r], gathered.begin() + displs[r] + counts[r]);
  return parts;
}

Result<std::vector<std::vector<uint8_t>>> MpiCluster::allgather(const std::vector<uint8_t>& mine,
                                                                std::string_view what) const {
  const auto t0 = std::chrono::steady_clock::now();
  auto parts = exchange(mine, what, nullptr);
  stats_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++stats_.calls;
  stats_.bytes_sent += mine.size();
  if (parts.ok())
    for (const auto& p : parts.value()) stats_.bytes_received += p.size();
  return parts;
}

Error MpiCluster::fail(const Error& why) const {
  auto r = exchange({}, "failure", &why);
  // A failing process's exchange always returns the agreed error.
  return r.ok() ? why : r.error();
}

}  // namespace wtex::encoder
