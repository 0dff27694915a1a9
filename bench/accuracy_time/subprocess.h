// Running one of the project's programs as a child process: arguments passed
// as they are (no shell), stdout and stderr captured into log files, wall
// time measured. A non-zero exit becomes an error that names the command,
// its exit status and the last lines it wrote, so a failed sweep step says
// what failed and why.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::bench {

struct ProgramCall {
  std::filesystem::path program;
  std::vector<std::string> args;
  std::filesystem::path log_stem;  // writes <log_stem>.out and <log_stem>.err
};

struct ProgramRun {
  double wall_seconds = 0;
  std::filesystem::path stdout_log, stderr_log;
};

// The call as one line a user can paste into a shell.
std::string command_line(const ProgramCall& call);

// Runs the program to completion. Error (InvalidData) when it cannot start,
// is killed by a signal or exits non-zero; the message holds the command,
// the status and the tail of its stderr (or stdout when stderr is empty).
Result<ProgramRun> run_program(const ProgramCall& call);

// The last `lines` non-empty lines of a text file ("" when unreadable).
std::string tail_lines(const std::filesystem::path& file, size_t lines);

}  // namespace wtex::bench
