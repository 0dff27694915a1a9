// Crash-safe output: data goes to a temporary file beside the target, which is
// flushed and renamed over the target only when complete. A crash, a kill or
// a full disk leaves the previous file (if any) untouched and never a partial
// file at the target path.
// A kill leaves "<target>.tmp.<pid>", which is never read as output and is
// removed by the next open() for the same target once that pid is gone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "common/core/result.h"

namespace wtex {

class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::filesystem::path target);
  ~AtomicFileWriter();  // removes the temporary file unless commit() succeeded
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  Status open();
  Status write(const void* data, size_t size);
  // Zero bytes until the file size is a multiple of `alignment`.
  Status pad_to(uint64_t alignment);
  uint64_t position() const { return position_; }
  // fsync + rename over the target. Without `sync` the data is not forced
  // to disk first: a power cut may then leave an empty or old file at the
  // target, but a crash or a kill still never leaves a partial one.
  Status commit(bool sync = true);

  const std::filesystem::path& temp_path() const { return temp_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  int fd_ = -1;
  uint64_t position_ = 0;
  bool committed_ = false;
  int pending_slot_ = -1;  // this writer's entry in the pending-file registry
};

// Removes the temporary file of every writer between open() and commit() or
// destruction: for a SIGINT/SIGTERM handler that exits at once (no
// destructor runs). Async-signal-safe: atomics and unlink() only.
void remove_pending_temp_files();

// Removes the files of `dir` named prefix + <pid> + suffix whose process no
// longer exists: what a SIGKILL between writing a staged file and renaming it
// leaves behind (no destructor runs). A live pid, even one reused by an
// unrelated process, keeps its file, and so does this process's own.
void remove_files_of_dead_processes(const std::filesystem::path& dir, const std::string& prefix,
                                    const std::string& suffix);

// Whether an atomic write to `target` can start, checked before long work
// so that a mistyped output path fails in a moment, not after an encode:
// the target is not a folder, and its folder exists, is a folder and is
// writable (the temporary file goes there).
Status check_output_file(const std::filesystem::path& target);

// Write a whole buffer atomically.
Status write_file_atomic(const std::filesystem::path& target, const void* data, size_t size);
Status write_file_atomic(const std::filesystem::path& target, const std::string& text);

// Read a whole file, refusing files above max_bytes.
Result<std::string> read_file(const std::filesystem::path& path, uint64_t max_bytes);

}  // namespace wtex
