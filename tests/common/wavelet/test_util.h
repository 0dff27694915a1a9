// Helpers shared by the wavelet tests: random tensors, temp folders and
// running a command (wtex-dwt, the system python) with its output captured.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "common/tensor/tensor.h"

namespace wtex::test {

template <typename T>
Tensor<T> random_tensor(const Shape& shape, uint32_t seed) {
  Tensor<T> t(shape);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  for (size_t i = 0; i < t.size(); ++i) t[i] = static_cast<T>(n(rng));
  return t;
}

template <typename T>
double max_abs(const Tensor<T>& t) {
  double m = 0;
  for (size_t i = 0; i < t.size(); ++i) m = std::max(m, std::fabs(static_cast<double>(t[i])));
  return m;
}

template <typename T>
double max_abs_diff(const Tensor<T>& a, const Tensor<T>& b) {
  EXPECT_EQ(a.shape(), b.shape());
  double m = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    m = std::max(m, std::fabs(static_cast<double>(a[i]) - static_cast<double>(b[i])));
  }
  return m;
}

template <typename T>
double energy(const Tensor<T>& t) {
  double e = 0;
  for (size_t i = 0; i < t.size(); ++i) e += static_cast<double>(t[i]) * static_cast<double>(t[i]);
  return e;
}

// Relative tolerances: float32 round-off through a few levels of 8-tap
// filters stays near 1e-6 of the peak; float64 near 1e-15.
template <typename T>
constexpr double rel_tol() {
  return sizeof(T) == 4 ? 1e-5 : 1e-12;
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

inline CommandResult run_command(const std::string& cmd) {
  CommandResult r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// A fresh folder per test under the build tree, removed on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::path(WTEX_BINARY_DIR) / "test-tmp" / name) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::filesystem::path operator/(const std::string& f) const { return path_ / f; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string wtex_dwt() { return std::string(WTEX_BINARY_DIR) + "/bin/wtex-dwt"; }
inline std::string python() { return std::string(WTEX_SYSTEM_PYTHON); }

}  // namespace wtex::test
