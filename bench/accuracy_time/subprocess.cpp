#include "bench/accuracy_time/subprocess.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <fstream>

namespace wtex::bench {

namespace {

// Single quotes keep every character but the quote itself literal in sh.
std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+") ==
                        std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  q += '\'';
  return q;
}

}  // namespace

std::string command_line(const ProgramCall& call) {
  std::string line = shell_quote(call.program.string());
  for (const auto& a : call.args) {
    line += ' ';
    line += shell_quote(a);
  }
  return line;
}

std::string tail_lines(const std::filesystem::path& file, size_t lines) {
  std::ifstream in(file);
  std::deque<std::string> last;
  std::string line;
  while (std::getline(in, line)) {
    // Progress output with carriage returns: keep what is visible last.
    if (auto cr = line.find_last_of('\r'); cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    last.push_back(line);
    if (last.size() > lines) last.pop_front();
  }
  std::string out;
  for (const auto& l : last) {
    if (!out.empty()) out += '\n';
    out += l;
  }
  return out;
}

Result<ProgramRun> run_program(const ProgramCall& call) {
  ProgramRun run;
  run.stdout_log = call.log_stem.string() + ".out";
  run.stderr_log = call.log_stem.string() + ".err";
  if (::access(call.program.c_str(), X_OK) != 0)
    return make_error(ErrorCode::NotFound, call.program.string() + ": program not found or not executable (build it, or "
                                                                   "pass --bin-dir)");
  std::vector<std::string> argv_store;
  argv_store.push_back(call.program.string());
  argv_store.insert(argv_store.end(), call.args.begin(), call.args.end());
  std::vector<char*> argv;
  for (auto& a : argv_store) argv.push_back(a.data());
  argv.push_back(nullptr);

  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) return make_error(ErrorCode::Io, "fork failed for " + call.program.string() + ": " + std::strerror(errno));
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    const int out = ::open(run.stdout_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(run.stderr_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0) ::_exit(126);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::close(out);
    ::close(err);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      return make_error(ErrorCode::Io, "waitpid failed for " + call.program.string() + ": " + std::strerror(errno));
  }
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::string why;
  if (WIFSIGNALED(status)) why = "was killed by signal " + std::to_string(WTERMSIG(status));
  else if (WIFEXITED(status) && WEXITSTATUS(status) == 126) why = "could not open its log files next to " + call.log_stem.string();
  else if (WIFEXITED(status) && WEXITSTATUS(status) == 127) why = "could not be started (exec failed)";
  else if (WIFEXITED(status) && WEXITSTATUS(status) != 0) why = "exited with status " + std::to_string(WEXITSTATUS(status));
  if (why.empty()) return run;
  // First line: the program, how it ended and its last words (what a table
  // cell shows); then the command and the lines before.
  std::string said = tail_lines(run.stderr_log, 4);
  if (said.empty()) said = tail_lines(run.stdout_log, 4);
  const size_t last = said.rfind('\n');
  std::string message = call.program.filename().string();
  message += ' ';
  message += why;
  if (!said.empty()) {
    message += ": ";
    message += last == std::string::npos ? said : said.substr(last + 1);
  }
  message += "\n  command: ";
  message += command_line(call);
  if (last != std::string::npos) {
    message += "\n  before that it said: ";
    message += said.substr(0, last);
  }
  return make_error(ErrorCode::InvalidData, message);
}

}  // namespace wtex::bench
