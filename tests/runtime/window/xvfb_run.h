// Running wtex-view's window under Xvfb from a test: xvfb-run with a free
// display, retried when the X server lost a race for it, and (asan preset)
// the X11/GLFW leak suppressions merged into LSAN_OPTIONS.
#pragma once

#include <string>

namespace window_test {

// Runs `args` (a shell command line) under xvfb-run; returns the command's
// exit status and its output in *log.
int run_xvfb(const std::string& args, std::string* log);

}  // namespace window_test
