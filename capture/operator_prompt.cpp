// Interactive and timed operator steps (see operator_prompt.h).
#include "capture/operator_prompt.h"

#include <unistd.h>

#include <cerrno>

#include "capture/interrupt.h"

namespace wtex::capture {

namespace {

Error interrupted_error() { return make_error(ErrorCode::Io, "interrupted while waiting for the operator"); }

class InteractivePrompt final : public OperatorPrompt {
 public:
  InteractivePrompt(std::FILE* out, int in_fd) : out_(out), in_(in_fd) {}
  Status request(const std::string& instruction) override {
    std::fprintf(out_, ">> %s, then press Enter (Ctrl-C stops; --resume continues later) ", instruction.c_str());
    std::fflush(out_);
    // read() rather than stdio: Ctrl-C must end the wait (EINTR), not restart it.
    for (;;) {
      if (interrupted()) {
        std::fputc('\n', out_);  // the error message starts on its own line
        return interrupted_error();
      }
      char c = 0;
      const ssize_t n = ::read(in_, &c, 1);
      if (n == 1) {
        if (c == '\n') return ok_status();
        continue;
      }
      if (n == 0) {
        std::fputc('\n', out_);
        return make_error(ErrorCode::InvalidArgument,
                          "standard input closed while waiting for the operator (for unattended captures use "
                          "--auto-advance SECONDS)");
      }
      if (errno != EINTR) return make_error(ErrorCode::Io, "cannot read the operator's answer from standard input");
    }
  }

 private:
  std::FILE* out_;
  int in_;
};

class AutoAdvance final : public OperatorPrompt {
 public:
  AutoAdvance(std::FILE* out, double seconds) : out_(out), seconds_(seconds) {}
  Status request(const std::string& instruction) override {
    std::fprintf(out_, ">> %s (waiting %g s)\n", instruction.c_str(), seconds_);
    std::fflush(out_);
    if (!interruptible_sleep(seconds_)) return interrupted_error();
    return ok_status();
  }

 private:
  std::FILE* out_;
  double seconds_;
};

}  // namespace

std::unique_ptr<OperatorPrompt> make_interactive_prompt(std::FILE* out, int in_fd) {
  return std::make_unique<InteractivePrompt>(out, in_fd);
}
std::unique_ptr<OperatorPrompt> make_auto_advance(std::FILE* out, double seconds) {
  return std::make_unique<AutoAdvance>(out, seconds);
}

}  // namespace wtex::capture
