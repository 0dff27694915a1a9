// Result<T>: a value or a named error, returned by library code instead of
// throwing or exiting. Programs print error().message() and exit non-zero.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace wtex {

// Error codes shared by every reader and writer in the project. Each code has
// a default description (error_code_name); the message adds the file and the
// specific problem.
enum class ErrorCode {
  Io,                  // the OS refused an open/read/write/rename
  BadMagic,            // the file is not of the expected kind
  Truncated,           // the file ends before a structure it declares
  ChecksumMismatch,    // a section's stored checksum does not match its bytes
  UnsupportedVersion,  // a major version this build does not read
  OutOfBounds,         // an offset/size/index points outside its container
  LimitExceeded,       // a count or size above a documented cap
  InvalidArgument,     // a caller/user value that cannot be used
  InvalidData,         // well-formed bytes with impossible content (NaN, …)
  Unsupported,         // valid input that this build cannot handle
  NotFound,            // a named file, section or key is missing
  OutOfMemory,         // host or GPU memory ran out (VK_ERROR_OUT_OF_*_MEMORY)
  DeviceLost,          // the GPU device stopped working mid-run (VK_ERROR_DEVICE_LOST)
};

const char* error_code_name(ErrorCode code);

class Error {
 public:
  Error(ErrorCode code, std::string message) : code_(code), message_(std::move(message)) {}
  ErrorCode code() const { return code_; }
  // "<CodeName>: <message>", ready to print.
  std::string message() const { return std::string(error_code_name(code_)) + ": " + message_; }
  const std::string& detail() const { return message_; }

 private:
  ErrorCode code_;
  std::string message_;
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}  // NOLINT
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

// Result<void> equivalent.
struct Ok {};
using Status = Result<Ok>;
inline Status ok_status() { return Ok{}; }

inline Error make_error(ErrorCode code, std::string message) { return Error(code, std::move(message)); }

}  // namespace wtex

// Propagate an error from an expression returning Result<T>/Status.
#define WTEX_TRY(expr)                                  \
  do {                                                  \
    auto wtex_try_result_ = (expr);                     \
    if (!wtex_try_result_.ok()) return wtex_try_result_.error(); \
  } while (0)
