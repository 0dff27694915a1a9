// Replays a fuzz target (tests/fuzz/targets) over its saved corpus under the
// normal build: every seed, every input the fuzzers kept, and every crasher
// ever found (tests/fuzz/corpus/<target>/crash-*). A crash, sanitizer report
// or broken invariant (the targets abort) fails the test and names the input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace fs = std::filesystem;

namespace {

// The input being replayed, printed if the target aborts or crashes (only
// async-signal-safe calls in the handler).
char g_current[4096] = "";

void report_current(int sig) {
  const char prefix[] = "\nfuzz replay: crashed on input ";
  (void)!::write(2, prefix, sizeof(prefix) - 1);
  (void)!::write(2, g_current, std::strlen(g_current));
  (void)!::write(2, "\n", 1);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::vector<fs::path> corpus_files() {
  std::vector<fs::path> files;
  std::stringstream dirs(WTEX_FUZZ_CORPORA);
  std::string dir;
  while (std::getline(dirs, dir, '|')) {
    if (dir.empty()) continue;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST(FuzzReplay, EveryCorpusInputRunsCleanly) {
  const auto files = corpus_files();
  ASSERT_FALSE(files.empty()) << "corpus folders " << WTEX_FUZZ_CORPORA << " are empty";
  for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, report_current);
  size_t bytes = 0;
  for (const auto& f : files) {
    std::snprintf(g_current, sizeof(g_current), "%s", f.c_str());
    std::ifstream in(f, std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(in)), {});
    ASSERT_TRUE(in.good() || in.eof()) << f;
    EXPECT_EQ(LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(data.data()), data.size()), 0) << f;
    bytes += data.size();
  }
  std::printf("replayed %zu inputs (%zu bytes) of %s\n", files.size(), bytes, WTEX_FUZZ_TARGET);
}
