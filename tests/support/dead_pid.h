// A pid that no process has: that of a child that has exited and been reaped
// (until the kernel hands it out again, which takes a full cycle of pids).
// For tests of the rules that remove what a killed process left behind.
#pragma once

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace wtex_test {

inline pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

}  // namespace wtex_test
