// The valid samples of every face of an image session in a temporary file
// instead of memory, for objects whose sample cache would not fit (docs/
// encoder.md, "Sample store"). Each face's samples are written once, while
// sampling, as fixed 32-byte records in the cache's order; every later pass
// reads one face back with pread into a per-thread buffer. Not mmap: mapped
// pages count in the process's RSS, pages read by pread stay in the kernel's
// page cache, which it drops under pressure.
//
// The file is unlinked as soon as it is created: it has no name on disk,
// and the kernel frees it when the descriptor closes, on every exit path
// (an error, SIGINT, SIGKILL) without any clean-up code.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "encoder/core/sample_store.h"

namespace wtex::encoder {

class DiskSampleStore final : public SampleStore {
 public:
  // Creates the (already unlinked) file in `dir` for `faces` faces.
  static Result<std::unique_ptr<DiskSampleStore>> create(const std::filesystem::path& dir, size_t faces);
  ~DiskSampleStore() override;
  DiskSampleStore(const DiskSampleStore&) = delete;
  DiskSampleStore& operator=(const DiskSampleStore&) = delete;

  // Stores the samples of `face`. Each face once; faces may be written from
  // several threads at a time, in any order.
  Status write_face(size_t face, const std::vector<CachedSample>& samples);

  size_t face_count() const override { return extents_.size(); }
  bool face_observed(size_t face) const override { return extents_[face].count > 0; }
  uint64_t valid_samples() const override;
  Status visit(size_t face, const SampleVisitor& visit) const override;
  Status scatter(const ResidualContext& ctx, size_t face, const ChannelBlocks& blocks,
                 std::vector<uint8_t>& present) const override;

  bool in_memory() const override { return false; }

  uint64_t file_bytes() const { return end_.load(); }
  static constexpr size_t kRecordBytes = 32;

 private:
  DiskSampleStore(int fd, std::string what, size_t faces);
  // Reads `face`'s samples into `out` (resized). Not reentrant per thread:
  // a visitor must not read the store again.
  Status read_face(size_t face, std::vector<CachedSample>& out) const;

  struct Extent {
    uint64_t offset = 0;
    uint64_t count = 0;  // samples
  };
  int fd_ = -1;
  std::string what_;  // names the file in errors: "<dir>/wtex-samples.<pid> (deleted)"
  std::atomic<uint64_t> end_{0};
  std::vector<Extent> extents_;
};

}  // namespace wtex::encoder
