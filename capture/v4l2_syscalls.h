// The system calls the V4L2 source makes, behind one interface, so tests can
// stand in a fake device (busy, padded rows, EINTR, EAGAIN, a driver that
// rounds controls) on a machine without a camera. The real implementation
// forwards to open/ioctl/mmap/select.
#pragma once

#include <sys/types.h>

#include <cstddef>

namespace wtex::capture {

class V4l2Syscalls {
 public:
  virtual ~V4l2Syscalls() = default;
  // Same contracts as the POSIX calls: -1 (MAP_FAILED for map) and errno on error.
  virtual int open(const char* path, int flags) = 0;
  virtual int close(int fd) = 0;
  virtual int ioctl(int fd, unsigned long request, void* arg) = 0;
  virtual void* map(size_t length, int fd, off_t offset) = 0;  // mmap(PROT_READ|PROT_WRITE, MAP_SHARED)
  virtual int unmap(void* addr, size_t length) = 0;
  // select() for readability with a timeout: > 0 ready, 0 timed out, -1 error.
  virtual int wait_readable(int fd, int timeout_ms) = 0;
};

V4l2Syscalls& real_v4l2_syscalls();

}  // namespace wtex::capture
