// A fresh, empty folder per test under the system temp directory, named after
// the test and the process, so that parallel ctest runs never share one. The
// folder is kept after the test (for inspection on failure); leftovers of
// earlier, finished processes are removed when the same test runs again.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>

namespace wtex_test {

inline std::filesystem::path scratch_dir() {
  namespace fs = std::filesystem;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string prefix = std::string("wtex_") + info->test_suite_name() + "_" + info->name() + "_";
  for (char& c : prefix)
    if (c == '/') c = '_';
  const fs::path tmp = fs::temp_directory_path();
  std::error_code ec;
  for (auto it = fs::directory_iterator(tmp, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    // Only folders of processes that no longer exist.
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) {
      std::error_code rm;
      fs::remove_all(it->path(), rm);
    }
  }
  const fs::path dir = tmp / (prefix + std::to_string(::getpid()));
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  return dir;
}

// Number of entries in a folder (0 if it does not exist).
inline size_t entry_count(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return 0;
  size_t n = 0;
  for (auto it = std::filesystem::directory_iterator(dir); it != std::filesystem::directory_iterator(); ++it) ++n;
  return n;
}

}  // namespace wtex_test
