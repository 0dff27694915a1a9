// Host memory running out (an address-space limit, ulimit -v) in the real
// wtex-encode: at each limit, from one it fits in down to the first it does
// not, it either encodes a valid container or stops with an OutOfMemory
// error and exit 1, never an abort, and leaves no output and no temporary
// file. On the small sphere the ray caster's device runs out first; with
// 64-texel patches the encoder's own buffers do, a std::bad_alloc that
// reaches main (common/core/guarded_main.h; parallel_for brings one thrown
// on a worker thread back to the caller's).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/container/container_reader.h"
#include "tests/robustness/support/child_process.h"
#include "tests/robustness/support/small_session.h"
#include "tests/support/address_sanitizer.h"

using namespace wtex_robust;

namespace {

using wtex_test::kAddressSanitizer;

// Encodes under each address-space limit in turn, from one the encode fits
// in down to ones it does not, and returns the output of the first run that
// ran out of memory ("" if none did). The first limit must succeed. The
// others skip the band just above the failure point, where an encode that
// still succeeds can take 10-20 times as long (seen: 7.6 s against 0.4 s at
// 320 MB; the cause, in Embree or the allocator, was not found), and stop
// before limits at which the loader cannot map the program's libraries.
std::string encode_until_out_of_memory(const std::vector<std::string>& extra, const std::string& name,
                                       const std::vector<long>& limits_mb) {
  const fs::path session = small_session();
  for (size_t k = 0; k < limits_mb.size(); ++k) {
    const long limit_mb = limits_mb[k];
    const fs::path dir = scratch() / (name + "_" + std::to_string(limit_mb));
    fs::create_directories(dir);
    const fs::path out = dir / "object.wtex";
    ChildOptions opt;
    opt.shell_prefix = "ulimit -v " + std::to_string(limit_mb * 1024);
    std::vector<std::string> args = {tool("wtex-encode"), session.string(), "-o", out.string(), "--ratio", "10", "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_child(args, dir / "encode.log", opt);
    EXPECT_TRUE(r.exited) << limit_mb << " MB: killed by signal " << r.signal << ":\n" << r.output;
    if (!r.exited) return r.output;
    if (k == 0) {
      EXPECT_EQ(r.exit_code, 0) << limit_mb << " MB should be enough:\n" << r.output;
    }
    if (r.exit_code == 0) {
      auto c = wtex::container::read_container(out);
      EXPECT_TRUE(c.ok()) << limit_mb << " MB: " << (c.ok() ? "" : c.error().message());
      continue;
    }
    EXPECT_EQ(r.exit_code, 1) << limit_mb << " MB:\n" << r.output;
    EXPECT_NE(r.output.find("wtex-encode: OutOfMemory: "), std::string::npos) << limit_mb << " MB:\n" << r.output;
    EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << limit_mb << " MB";
    EXPECT_TRUE(entries_containing(dir, ".tmp.").empty()) << limit_mb << " MB";
    std::printf("%s, %ld MB: %s", name.c_str(), limit_mb, r.output.c_str());
    return r.output;
  }
  return "";
}

constexpr const char* kAsanSkip =
    "AddressSanitizer reserves terabytes of address space, so no ulimit -v lets it start; the release build runs "
    "this test";

// On the small sphere the ray caster's device (Embree) is the first to ask
// for much memory: its OutOfMemory error names Embree.
TEST(HostMemory, EncodeUnderShrinkingAddressSpaceEitherSucceedsOrFailsCleanly) {
  if (kAddressSanitizer) GTEST_SKIP() << kAsanSkip;
  const std::string out = encode_until_out_of_memory({}, "shadow", {1024, 256, 224, 192});
  EXPECT_NE(out.find("Embree"), std::string::npos) << out;
}

// With 64-texel patches the encoder's own buffers outgrow the limit before
// Embree's device does: a std::bad_alloc, on the main thread or a worker's,
// that reaches main.
TEST(HostMemory, BadAllocInTheEncoderIsAnErrorLineNotAnAbort) {
  if (kAddressSanitizer) GTEST_SKIP() << kAsanSkip;
  const std::string out = encode_until_out_of_memory({"-m", "64"}, "m64", {2048, 352, 320, 288});
  EXPECT_NE(out.find("out of host memory"), std::string::npos) << out;
}

}  // namespace
