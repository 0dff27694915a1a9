// wtex-encode under mpirun (docs/scale.md). Every process runs on this
// machine over shared memory and loopback only (--mca btl self,vader); CI
// runs as root, where OpenMPI wants OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/program_runner.h"
#include "tests/support/address_sanitizer.h"

namespace {

namespace fs = std::filesystem;

fs::path scratch() { return wtex_test::process_scratch("wtex_mpi_test"); }

// fish.json at a quarter of the pixels and a third of the views: 4,212
// faces, 17 groups of 256 for the processes to share.
const fs::path& small_fish() {
  static const fs::path dir = [] {
    const fs::path scenes = fs::path(WTEX_SOURCE_DIR) / "assets/scenes";
    std::ifstream in(scenes / "fish.json");
    nlohmann::json s = nlohmann::json::parse(in);
    s["mesh"]["gltf"] = (scenes / s["mesh"]["gltf"].get<std::string>()).lexically_normal().string();
    s["camera"]["width"] = 320;
    s["camera"]["height"] = 240;
    s["rig"]["steps"] = 12;
    s["rig"]["step_deg"] = 30;
    std::ofstream(scratch() / "fish.json") << s.dump(2);
    const fs::path out = scratch() / "fish";
    std::string log;
    const std::string cmd = wtex_test::program("wtex-simulate").string() + " " + (scratch() / "fish.json").string() +
                            " -o " + out.string() + " --quiet";
    if (wtex_test::run_program(cmd, scratch(), &log) != 0) throw std::runtime_error("wtex-simulate: " + log);
    return out;
  }();
  return dir;
}

std::string encode_args(const std::string& output, const std::string& flags, int patch = 8) {
  // Appended piece by piece: g++ 12 warns (-Wrestrict, a false positive) on
  // the same chain of operator+.
  std::string a = " ";
  a += small_fish().string();
  a += " -o ";
  a += (scratch() / output).string();
  a += " -m ";
  a += std::to_string(patch);
  a += " --threads 1 -q ";
  a += flags;
  return a;
}

// OpenMPI's own allocations are not this project's to fix: leak checking is
// off inside the launched processes (address checking stays on).
const char* kMpiEnv =
    "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 ";

std::string mpirun(int processes) {
  return std::string(kMpiEnv) + "mpirun -np " + std::to_string(processes) + " --oversubscribe --mca btl self,vader ";
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

bool leftovers(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) return true;
  return false;
}

class MpiEncode : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef WTEX_ENCODE_HAS_MPI
    GTEST_SKIP() << "wtex-encode is built without MPI (CMake did not find it)";
#endif
  }
};

// The byte split's walk (--ratio) and the PSNR search (--psnr, which reads
// the histogram's energies): 3 processes for the first, 2 for the second.
TEST_F(MpiEncode, TwoAndThreeProcessesWriteTheOneProcessBytes) {
  for (const auto& [flags, processes] : {std::pair<std::string, std::vector<int>>{"--ratio 20", {2, 3}},
                                         std::pair<std::string, std::vector<int>>{"--psnr 30", {2}}}) {
    std::string log;
    const std::string encode = wtex_test::program("wtex-encode").string();
    ASSERT_EQ(wtex_test::run_program(encode + encode_args("one.wtex", flags + " --force"), scratch(), &log), 0) << log;
    const std::string one = bytes_of(scratch() / "one.wtex");
    ASSERT_FALSE(one.empty());
    for (int n : processes) {
      ASSERT_EQ(wtex_test::run_program(mpirun(n) + encode + encode_args("many.wtex", flags + " --force"), scratch(), &log),
                0)
          << log;
      EXPECT_NE(log.find("processes         " + std::to_string(n)), std::string::npos) << log;
      EXPECT_TRUE(bytes_of(scratch() / "many.wtex") == one) << flags << ", " << n << " processes: the bytes differ";
    }
  }
}

// Rank 1 cannot create its sample store; rank 0 learns it at the first
// collective and prints it once, naming the rank; no file is written.
TEST_F(MpiEncode, AFailureInOneProcessIsPrintedOnceAndWritesNothing) {
  const std::string encode = wtex_test::program("wtex-encode").string();
  const std::string args = encode_args("failed.wtex", "--sample-store disk");
  std::string log;
  const std::string cmd = std::string(kMpiEnv) + "mpirun --oversubscribe --mca btl self,vader -np 1 " + encode + args +
                          " : -np 1 env TMPDIR=" + (scratch() / "missing").string() + " " + encode + args;
  EXPECT_NE(wtex_test::run_program(cmd, scratch(), &log), 0) << log;
  const std::string line = "rank 1: the temporary folder for the sample store";
  const size_t at = log.find(line);
  ASSERT_NE(at, std::string::npos) << log;
  EXPECT_EQ(log.find(line, at + 1), std::string::npos) << "printed more than once:\n" << log;
  EXPECT_FALSE(fs::exists(scratch() / "failed.wtex"));
  EXPECT_FALSE(leftovers(scratch()));
}

using wtex_test::kAddressSanitizer;

// Rank 1 runs under an address-space limit and runs out of host memory: an
// error in a collective like any other (not an exception unwinding into
// MPI_Finalize while rank 0 waits), printed once by rank 0, no file. The
// limit at which that happens depends on the libraries, so a few are tried,
// each run under `timeout` (a hang fails the test instead of blocking it).
TEST_F(MpiEncode, OutOfMemoryInOneProcessIsPrintedOnceAndWritesNothing) {
  if (kAddressSanitizer) GTEST_SKIP() << "ASan reserves more address space than any limit leaves";
  const std::string encode = wtex_test::program("wtex-encode").string();
  const std::string args = encode_args("oom.wtex", "");
  bool seen = false;
  for (int kb : {450000, 400000, 360000, 320000, 280000, 240000, 200000}) {
    std::string log;
    const std::string cmd = std::string(kMpiEnv) + "timeout 120 mpirun --oversubscribe --mca btl self,vader -np 1 " +
                            encode + args + " : -np 1 sh -c 'ulimit -v " + std::to_string(kb) + "; exec " + encode +
                            args + "'";
    const int rc = wtex_test::run_program(cmd, scratch(), &log);
    ASSERT_NE(rc, 124) << "timed out at " << kb << " KB:\n" << log;
    if (rc == 0) {  // the limit still left enough: try a lower one
      fs::remove(scratch() / "oom.wtex");
      continue;
    }
    const std::string line = "OutOfMemory: rank 1: ";
    const size_t at = log.find(line);
    ASSERT_NE(at, std::string::npos) << kb << " KB:\n" << log;
    EXPECT_EQ(log.find(line, at + 1), std::string::npos) << "printed more than once:\n" << log;
    EXPECT_FALSE(fs::exists(scratch() / "oom.wtex"));
    seen = true;
    break;
  }
  EXPECT_TRUE(seen) << "no limit made rank 1 run out of memory";
}

// One of two processes is killed mid-encode: mpirun ends the job, the
// other process removes what it staged, and no output is left.
TEST_F(MpiEncode, AKilledProcessEndsTheJobWithoutOutput) {
  const std::string encode = wtex_test::program("wtex-encode").string();
  const fs::path marker = scratch() / "killed.wtex";
  const std::string match = "wtex-encode " + small_fish().string() + " -o " + marker.string();
  // In the background: mpirun (m = 16: an encode of seconds, not one);
  // once both processes run, wait a moment, then SIGKILL the newer one. The
  // script's status is mpirun's.
  const std::string script = mpirun(2) + encode + encode_args("killed.wtex", "", 16) + " & job=$!; " +
                             "for i in $(seq 1 300); do [ \"$(pgrep -f '" + match + "' | wc -l)\" -ge 2 ] && break; " +
                             "sleep 0.05; done; sleep 0.5; pkill -9 -n -f '" + match + "'; wait $job";
  std::ofstream(scratch() / "kill.sh") << script << "\n";
  std::string log;
  EXPECT_NE(wtex_test::run_program("bash " + (scratch() / "kill.sh").string(), scratch(), &log), 0) << log;
  // mpirun says which process died of the signal: the kill hit mid-run.
  EXPECT_NE(log.find("signal 9"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(marker)) << log;
  EXPECT_FALSE(leftovers(scratch())) << log;
}

}  // namespace
