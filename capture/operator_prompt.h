// Telling the operator what to set up before a shot, and waiting until it is
// done: a prompt answered with Enter, or a fixed wait for motorized stages
// (--auto-advance SECONDS).
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "common/core/result.h"

namespace wtex::capture {

class OperatorPrompt {
 public:
  virtual ~OperatorPrompt() = default;
  // Shows `instruction` and returns once the scene is ready. Errors: the
  // operator's input closed, or an interruption (Ctrl-C).
  virtual Status request(const std::string& instruction) = 0;
};

// Prints to `out` and reads a line from file descriptor `in_fd` (stdin).
std::unique_ptr<OperatorPrompt> make_interactive_prompt(std::FILE* out, int in_fd = 0);
// Prints the instruction and waits `seconds` (interruptible).
std::unique_ptr<OperatorPrompt> make_auto_advance(std::FILE* out, double seconds);

}  // namespace wtex::capture
