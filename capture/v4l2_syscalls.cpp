// Pass-through to the kernel.
#include "capture/v4l2_syscalls.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/select.h>
#include <unistd.h>

namespace wtex::capture {

namespace {

class RealSyscalls final : public V4l2Syscalls {
 public:
  int open(const char* path, int flags) override { return ::open(path, flags | O_CLOEXEC); }
  int close(int fd) override { return ::close(fd); }
  int ioctl(int fd, unsigned long request, void* arg) override { return ::ioctl(fd, request, arg); }
  void* map(size_t length, int fd, off_t offset) override {
    return ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, offset);
  }
  int unmap(void* addr, size_t length) override { return ::munmap(addr, length); }
  int wait_readable(int fd, int timeout_ms) override {
    fd_set set;
    FD_ZERO(&set);
    FD_SET(fd, &set);
    timeval tv{};
    tv.tv_sec = timeout_ms / 1000;
    tv.tv_usec = (timeout_ms % 1000) * 1000;
    return ::select(fd + 1, &set, nullptr, nullptr, &tv);
  }
};

}  // namespace

V4l2Syscalls& real_v4l2_syscalls() {
  static RealSyscalls real;
  return real;
}

}  // namespace wtex::capture
