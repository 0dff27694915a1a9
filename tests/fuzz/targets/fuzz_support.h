// Shared by the fuzz targets: a way to hand fuzzer bytes to readers that take
// a path, and a check that turns a broken invariant into a crash libFuzzer
// (and the corpus replay test) reports. Included by the targets only.
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace wtex_fuzz {

// A broken invariant is a bug even when nothing crashed: abort, so that both
// libFuzzer and the replay test fail on it.
inline void require(bool ok, const char* what, const std::string& detail = {}) {
  if (ok) return;
  std::fprintf(stderr, "fuzz invariant broken: %s %s\n", what, detail.c_str());
  std::abort();
}

// Every error must name the file it is about.
inline void require_names(const std::string& message, const std::string& name) {
  require(message.find(name) != std::string::npos, "error message does not name the file:", message);
}

// An anonymous in-memory file (memfd) reached through /proc/self/fd/N, so
// path-taking readers (OpenEXR, the .npy reader) read fuzzer bytes without
// touching the disk. Rewritten for every input.
class MemoryFile {
 public:
  explicit MemoryFile(const char* label) {
    fd_ = ::memfd_create(label, MFD_CLOEXEC);
    require(fd_ >= 0, "memfd_create failed");
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  ~MemoryFile() { ::close(fd_); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;

  const std::filesystem::path& set(const uint8_t* data, size_t size) {
    require(::ftruncate(fd_, 0) == 0, "ftruncate failed");
    size_t done = 0;
    while (done < size) {
      const ssize_t n = ::pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
      require(n > 0, "pwrite failed");
      done += static_cast<size_t>(n);
    }
    return path_;
  }

 private:
  int fd_ = -1;
  std::filesystem::path path_;
};

// A per-process scratch folder (in /dev/shm when it exists: no disk wear
// from millions of executions), removed at exit.
inline const std::filesystem::path& scratch_dir(const std::string& prefix) {
  struct Dir {
    std::filesystem::path path;
    explicit Dir(const std::string& p) {
      std::error_code ec;
      const std::filesystem::path shm = "/dev/shm";
      const auto root = std::filesystem::is_directory(shm, ec) ? shm : std::filesystem::temp_directory_path();
      path = root / (p + "_" + std::to_string(::getpid()));
      std::filesystem::remove_all(path, ec);
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static Dir dir(prefix);
  return dir.path;
}

inline void write_bytes(const std::filesystem::path& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  require(static_cast<bool>(out), "cannot write scratch file", path.string());
}

}  // namespace wtex_fuzz
