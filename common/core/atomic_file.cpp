#include "common/core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

namespace wtex {

namespace fs = std::filesystem;

namespace {

// The temporary files open now, readable from a signal handler: fixed
// slots (no allocation), each free, being filled, or holding a path. More
// writers open at once than slots just go unregistered (a stale temporary
// is still removed by the next run, as after SIGKILL).
enum : int { kSlotFree = 0, kSlotFilling = 1, kSlotHeld = 2 };
struct PendingSlot {
  std::atomic<int> state{kSlotFree};
  char path[4096];
};
std::array<PendingSlot, 32> g_pending;

int register_pending(const fs::path& temp) {
  const std::string& p = temp.native();
  if (p.size() >= sizeof(PendingSlot::path)) return -1;
  for (size_t i = 0; i < g_pending.size(); ++i) {
    int expected = kSlotFree;
    if (!g_pending[i].state.compare_exchange_strong(expected, kSlotFilling)) continue;
    std::memcpy(g_pending[i].path, p.c_str(), p.size() + 1);
    g_pending[i].state.store(kSlotHeld);
    return static_cast<int>(i);
  }
  return -1;
}

void unregister_pending(int& slot) {
  if (slot >= 0) g_pending[static_cast<size_t>(slot)].state.store(kSlotFree);
  slot = -1;
}

}  // namespace

void remove_pending_temp_files() {
  for (auto& s : g_pending)
    if (s.state.load() == kSlotHeld) ::unlink(s.path);
}

AtomicFileWriter::AtomicFileWriter(fs::path target) : target_(std::move(target)) {
  // Same directory as the target, so rename() is atomic (same file system).
  temp_ = target_;
  temp_ += ".tmp." + std::to_string(::getpid());
}

void remove_files_of_dead_processes(const fs::path& dir_in, const std::string& prefix, const std::string& suffix) {
  const fs::path dir = dir_in.empty() ? fs::path(".") : dir_in;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));  // at most 9 digits: fits
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  unregister_pending(pending_slot_);
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

Status AtomicFileWriter::open() {
  // A kill between open() and commit() leaves "<target>.tmp.<pid>"; it is
  // never output (readers open the target name, which appears by rename
  // alone), and the next writer of the target removes it once that pid is gone.
  remove_files_of_dead_processes(target_.parent_path(), target_.filename().string() + ".tmp.", "");
  // Registered before it exists, so a signal in between finds no gap.
  if (pending_slot_ < 0) pending_slot_ = register_pending(temp_);
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0)
    return make_error(ErrorCode::Io, target_.string() + ": cannot create temporary file " +
                                         temp_.string() + ": " + std::strerror(errno));
  return ok_status();
}

Status AtomicFileWriter::write(const void* data, size_t size) {
  if (fd_ < 0) return make_error(ErrorCode::Io, target_.string() + ": write before open");
  const char* p = static_cast<const char*>(data);
  size_t left = size;
  while (left > 0) {
    ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return make_error(ErrorCode::Io, target_.string() + ": write failed: " + std::strerror(errno));
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  position_ += size;
  return ok_status();
}

Status AtomicFileWriter::pad_to(uint64_t alignment) {
  if (alignment <= 1) return ok_status();
  uint64_t rem = position_ % alignment;
  if (rem == 0) return ok_status();
  std::vector<char> zeros(alignment - rem, 0);
  return write(zeros.data(), zeros.size());
}

Status AtomicFileWriter::commit(bool sync) {
  if (fd_ < 0) return make_error(ErrorCode::Io, target_.string() + ": commit before open");
  if (sync && ::fsync(fd_) != 0)
    return make_error(ErrorCode::Io, target_.string() + ": fsync failed: " + std::strerror(errno));
  if (::close(fd_) != 0) {
    fd_ = -1;
    return make_error(ErrorCode::Io, target_.string() + ": close failed: " + std::strerror(errno));
  }
  fd_ = -1;
  if (::rename(temp_.c_str(), target_.c_str()) != 0)
    return make_error(ErrorCode::Io, target_.string() + ": rename failed: " + std::strerror(errno));
  committed_ = true;
  unregister_pending(pending_slot_);
  return ok_status();
}

Status check_output_file(const fs::path& target) {
  const std::string name = target.string();
  if (target.empty()) return make_error(ErrorCode::InvalidArgument, "the output path is empty");
  std::error_code ec;
  if (fs::is_directory(target, ec))
    return make_error(ErrorCode::InvalidArgument, name + ": is a folder; give the path of the file to write");
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::exists(parent, ec))
    return make_error(ErrorCode::NotFound, name + ": its folder " + parent.string() + " does not exist");
  if (!fs::is_directory(parent, ec))
    return make_error(ErrorCode::Io, name + ": " + parent.string() + " is not a folder");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    return make_error(ErrorCode::Io, name + ": cannot write in " + parent.string() + ": " + std::strerror(errno));
  return ok_status();
}

Status write_file_atomic(const fs::path& target, const void* data, size_t size) {
  AtomicFileWriter w(target);
  WTEX_TRY(w.open());
  WTEX_TRY(w.write(data, size));
  return w.commit();
}

Status write_file_atomic(const fs::path& target, const std::string& text) {
  return write_file_atomic(target, text.data(), text.size());
}

Result<std::string> read_file(const fs::path& path, uint64_t max_bytes) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    return make_error(ErrorCode::NotFound, path.string() + ": no such file");
  uint64_t size = fs::file_size(path, ec);
  if (ec) return make_error(ErrorCode::Io, path.string() + ": cannot stat: " + ec.message());
  if (size > max_bytes)
    return make_error(ErrorCode::LimitExceeded, path.string() + ": file is " + std::to_string(size) +
                                                    " bytes, above the limit of " +
                                                    std::to_string(max_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(ErrorCode::Io, path.string() + ": cannot open for reading");
  std::string data(size, '\0');
  in.read(data.data(), static_cast<std::streamsize>(size));
  if (static_cast<uint64_t>(in.gcount()) != size)
    return make_error(ErrorCode::Io, path.string() + ": short read");
  return data;
}

}  // namespace wtex
