/* LD_PRELOAD shim for the interruption tests (kill_test.cpp): the process
 * stops itself (SIGSTOP) at a chosen point of a crash-safe write, so that
 * the test can inspect the files and SIGKILL it exactly there.
 *   WTEX_STOP_AT_TEMP_WRITE=N  before the N-th write() (counting from 1) to
 *                              a file whose path contains ".tmp." (an
 *                              AtomicFileWriter temporary); with
 *                              WTEX_STOP_PARTIAL=1 that write first puts
 *                              half its bytes in the file, so the process
 *                              stops (and is killed) with a half-written file;
 *   WTEX_STOP_BEFORE_FILE_RENAME=S / WTEX_STOP_BEFORE_DIR_RENAME=S  before
 *                              rename()/renameat2() of a file / folder whose
 *                              path contains S (an atomic file's commit, the
 *                              session writer's final move or swap).
 * Without these variables every call goes straight to libc. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static int g_temp_writes = 0;

ssize_t write(int fd, const void* buf, size_t n) {
  static ssize_t (*real)(int, const void*, size_t) = NULL;
  if (!real) real = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  const char* at = getenv("WTEX_STOP_AT_TEMP_WRITE");
  if (at && fd > 2) {
    char link[64], target[4096];
    snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    const ssize_t len = readlink(link, target, sizeof target - 1);
    if (len > 0) {
      target[len] = '\0';
      if (strstr(target, ".tmp.") && __atomic_add_fetch(&g_temp_writes, 1, __ATOMIC_SEQ_CST) == atoi(at)) {
        if (getenv("WTEX_STOP_PARTIAL") && n > 1) {
          const ssize_t half = real(fd, buf, n / 2);  // the caller loops over short writes
          raise(SIGSTOP);
          return half;
        }
        raise(SIGSTOP);
      }
    }
  }
  return real(fd, buf, n);
}

static void maybe_stop_before_rename(const char* from) {
  const char* dir = getenv("WTEX_STOP_BEFORE_DIR_RENAME");
  const char* file = getenv("WTEX_STOP_BEFORE_FILE_RENAME");
  struct stat st;
  if (!from || stat(from, &st) != 0) return;
  if (dir && strstr(from, dir) && S_ISDIR(st.st_mode)) raise(SIGSTOP);
  if (file && strstr(from, file) && S_ISREG(st.st_mode)) raise(SIGSTOP);
}

int rename(const char* from, const char* to) {
  static int (*real)(const char*, const char*) = NULL;
  if (!real) real = (int (*)(const char*, const char*))dlsym(RTLD_NEXT, "rename");
  maybe_stop_before_rename(from);
  return real(from, to);
}

int renameat2(int fromfd, const char* from, int tofd, const char* to, unsigned int flags) {
  static int (*real)(int, const char*, int, const char*, unsigned int) = NULL;
  if (!real) real = (int (*)(int, const char*, int, const char*, unsigned int))dlsym(RTLD_NEXT, "renameat2");
  maybe_stop_before_rename(from);
  return real(fromfd, from, tofd, to, flags);
}
