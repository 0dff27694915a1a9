#include "common/core/atomic_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/dead_pid.h"

namespace fs = std::filesystem;

namespace {
fs::path scratch_dir(const char* name) {
  fs::path d = fs::temp_directory_path() / ("wtex_core_test_" + std::string(name));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
using wtex_test::dead_pid;
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
}  // namespace

TEST(AtomicFile, WritesAndRenames) {
  fs::path d = scratch_dir("writes");
  ASSERT_TRUE(wtex::write_file_atomic(d / "a.txt", std::string("hello")).ok());
  EXPECT_EQ(slurp(d / "a.txt"), "hello");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(AtomicFile, AbandonedWriteKeepsPreviousFileAndLeavesNoTemp) {
  fs::path d = scratch_dir("abandon");
  ASSERT_TRUE(wtex::write_file_atomic(d / "a.txt", std::string("old")).ok());
  {
    wtex::AtomicFileWriter w(d / "a.txt");
    ASSERT_TRUE(w.open().ok());
    ASSERT_TRUE(w.write("new-partial", 11).ok());
    EXPECT_TRUE(fs::exists(w.temp_path()));
    // No commit: the destructor must discard the temporary.
  }
  EXPECT_EQ(slurp(d / "a.txt"), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(AtomicFile, PadToAlignsPosition) {
  fs::path d = scratch_dir("pad");
  wtex::AtomicFileWriter w(d / "p.bin");
  ASSERT_TRUE(w.open().ok());
  ASSERT_TRUE(w.write("abc", 3).ok());
  ASSERT_TRUE(w.pad_to(64).ok());
  EXPECT_EQ(w.position(), 64u);
  ASSERT_TRUE(w.commit().ok());
  EXPECT_EQ(fs::file_size(d / "p.bin"), 64u);
}

TEST(AtomicFile, UnwritableDirectoryIsNamedError) {
  auto st = wtex::write_file_atomic("/nonexistent-dir/x.bin", std::string("x"));
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), wtex::ErrorCode::Io);
  EXPECT_NE(st.error().message().find("/nonexistent-dir/x.bin"), std::string::npos);
}

TEST(ReadFile, RefusesAboveLimitAndMissing) {
  fs::path d = scratch_dir("read");
  ASSERT_TRUE(wtex::write_file_atomic(d / "big", std::string(100, 'x')).ok());
  auto r = wtex::read_file(d / "big", 10);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), wtex::ErrorCode::LimitExceeded);
  auto m = wtex::read_file(d / "missing", 10);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code(), wtex::ErrorCode::NotFound);
  auto ok = wtex::read_file(d / "big", 100);
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->size(), 100u);
}

TEST(AtomicFile, FilesOfDeadProcessesAreRemovedAndNoOthers) {
  fs::path d = scratch_dir("dead");
  const std::string dead = std::to_string(dead_pid()), self = std::to_string(::getpid());
  const std::vector<std::string> removed = {".f.pending-" + dead + ".png"};
  const std::vector<std::string> kept = {
      ".f.pending-" + self + ".png",      // this process is staging it
      ".f.pending-1.png",                 // pid 1 is alive
      ".f.pending-" + dead + ".exr",      // another suffix
      ".g.pending-" + dead + ".png",      // another prefix
      ".f.pending-12ab.png",              // not a pid
      ".f.pending-1234567890123.png",     // too many digits for a pid
      "f.png",                            // the output itself
  };
  for (const auto& n : removed) std::ofstream(d / n) << "x";
  for (const auto& n : kept) std::ofstream(d / n) << "x";
  wtex::remove_files_of_dead_processes(d, ".f.pending-", ".png");
  for (const auto& n : removed) EXPECT_FALSE(fs::exists(d / n)) << n;
  for (const auto& n : kept) EXPECT_TRUE(fs::exists(d / n)) << n;
}

TEST(AtomicFile, OpenRemovesTheTemporaryOfAKilledWriter) {
  fs::path d = scratch_dir("killed");
  const fs::path stale = d / ("a.txt.tmp." + std::to_string(dead_pid()));
  std::ofstream(stale) << "partial";
  ASSERT_TRUE(wtex::write_file_atomic(d / "a.txt", std::string("new")).ok());
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_EQ(slurp(d / "a.txt"), "new");
}

// Checked before long work: a folder as the target, a missing or
// unwritable folder, each named; a new or existing file in a writable
// folder passes and nothing is created.
TEST(AtomicFile, CheckOutputFileNamesWhatIsWrongWithThePath) {
  const fs::path d = scratch_dir("check_output");
  EXPECT_TRUE(wtex::check_output_file(d / "new.wtex").ok());
  EXPECT_FALSE(fs::exists(d / "new.wtex"));
  std::ofstream(d / "old.wtex") << "x";
  EXPECT_TRUE(wtex::check_output_file(d / "old.wtex").ok());

  auto folder = wtex::check_output_file(d);
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().message().find("is a folder"), std::string::npos) << folder.error().message();

  auto missing = wtex::check_output_file(d / "no_such_folder" / "x.wtex");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code(), wtex::ErrorCode::NotFound);
  EXPECT_NE(missing.error().message().find("no_such_folder does not exist"), std::string::npos)
      << missing.error().message();

  auto under_file = wtex::check_output_file(d / "old.wtex" / "x.wtex");
  ASSERT_FALSE(under_file.ok());
  EXPECT_NE(under_file.error().message().find("is not a folder"), std::string::npos) << under_file.error().message();

  EXPECT_FALSE(wtex::check_output_file("").ok());
  if (::geteuid() != 0) {  // root writes anywhere
    const fs::path ro = d / "read_only";
    fs::create_directories(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    auto denied = wtex::check_output_file(ro / "x.wtex");
    fs::permissions(ro, fs::perms::owner_all);
    ASSERT_FALSE(denied.ok());
    EXPECT_NE(denied.error().message().find("cannot write in"), std::string::npos) << denied.error().message();
  }
}
