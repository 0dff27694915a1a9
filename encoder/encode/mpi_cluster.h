// The processes of an `mpirun` / `srun` launch as wtex-encode's cluster
// (encoder/core/cluster.h, docs/scale.md). Built only when CMake finds MPI.
#pragma once

#include <memory>
#include <string>

#include "encoder/core/cluster.h"

namespace wtex::encoder {

// Whether this process was started by an MPI launcher (OpenMPI's mpirun, or
// srun with PMI/PMIx): only then is MPI initialised, so that a plain
// `wtex-encode` stays the single-process tool it is without MPI.
bool launched_by_mpi();

class MpiCluster final : public Cluster {
 public:
  // MPI_Init; the destructor calls MPI_Finalize.
  static Result<std::unique_ptr<MpiCluster>> start(int* argc, char*** argv);
  ~MpiCluster() override;
  MpiCluster(const MpiCluster&) = delete;
  MpiCluster& operator=(const MpiCluster&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  Result<std::vector<std::vector<uint8_t>>> allgather(const std::vector<uint8_t>& mine,
                                                      std::string_view what) const override;
  Error fail(const Error& why) const override;
  bool agreed(const Error& e) const override { return !agreed_.empty() && e.message() == agreed_; }
  CollectiveStats stats() const override { return stats_; }

 private:
  MpiCluster(int rank, int size) : rank_(rank), size_(size) {}
  // One collective: every process's header, then every payload (or, when
  // any process failed, the failing processes' messages).
  Result<std::vector<std::vector<uint8_t>>> exchange(const std::vector<uint8_t>& payload, std::string_view what,
                                                     const Error* failure) const;

  int rank_ = 0, size_ = 1;
  mutable std::string agreed_;  // the message of the last error every process returned
  mutable CollectiveStats stats_;
};

}  // namespace wtex::encoder
