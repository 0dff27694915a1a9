// wtex-dwt as a program: bad input gives a message naming the file, a
// non-zero exit and no output file; the round-trip report is consistent.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/tensor/npy.h"
#include "tests/common/wavelet/test_util.h"

using namespace wtex;

namespace {

void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary);
  f << bytes;
}

// A version 1.0 .npy file with an arbitrary header dict and payload.
std::string craft_npy(const std::string& dict, size_t payload_bytes) {
  std::string h = dict;
  while ((10 + h.size() + 1) % 64 != 0) h += ' ';
  h += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out.push_back(static_cast<char>(h.size() & 0xFF));
  out.push_back(static_cast<char>(h.size() >> 8));
  return out + h + std::string(payload_bytes, '\0');
}

struct BadCase {
  const char* name;
  std::string file_bytes;  // empty: use a valid (3,16,16,36) float32 file
  std::string args;
  std::string expect_in_message;
};

}  // namespace

TEST(DwtTool, HelpListsCommands) {
  auto r = test::run_command(test::wtex_dwt() + " --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* cmd : {"forward", "inverse", "roundtrip"}) EXPECT_NE(r.output.find(cmd), std::string::npos);
  r = test::run_command(test::wtex_dwt() + " forward --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("--levels"), std::string::npos);
}

TEST(DwtTool, BadInputIsRefusedClearly) {
  test::TempDir dir("dwt_tool_bad");
  const std::vector<BadCase> cases = {
      {"text.npy", "this is not numpy\n", "--levels 1", "not a .npy file"},
      {"int32.npy", craft_npy("{'descr': '<i4', 'fortran_order': False, 'shape': (4,), }", 16), "--levels 1", "'<i4'"},
      {"fortran.npy", craft_npy("{'descr': '<f4', 'fortran_order': True, 'shape': (4, 4), }", 64), "--levels 1",
       "Fortran"},
      {"truncated.npy", craft_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (8, 8), }", 100), "--levels 1",
       "needs 512 data bytes"},
      {"levels.npy", "", "--levels 3 --axes 1,2,3", "axis 3 (length 36) is not divisible by 2^3"},
      {"axis.npy", "", "--levels 1 --axes 1,4", "axis 4 is out of range"},
      {"wavelet.npy", "", "--levels 1 --wavelet db3", "unknown wavelet 'db3'"},
  };
  for (const BadCase& c : cases) {
    const auto in = dir / c.name;
    if (c.file_bytes.empty()) {
      ASSERT_TRUE(write_npy(in, Tensor<float>({3, 16, 16, 36})).ok());
    } else {
      write_bytes(in, c.file_bytes);
    }
    for (const char* cmd : {"forward", "inverse"}) {
      const auto out = dir / (std::string("out_") + c.name);
      auto r = test::run_command(test::wtex_dwt() + " " + cmd + " " + in.string() + " " + out.string() + " " + c.args);
      EXPECT_NE(r.exit_code, 0) << c.name;
      EXPECT_NE(r.output.find(c.expect_in_message), std::string::npos) << c.name << ": " << r.output;
      if (std::string(c.name) != "wavelet.npy") {
        EXPECT_NE(r.output.find(in.string()), std::string::npos) << c.name << " message lacks the file: " << r.output;
      }
      EXPECT_FALSE(std::filesystem::exists(out)) << c.name;
    }
  }
  auto r = test::run_command(test::wtex_dwt() + " forward " + (dir / "missing.npy").string() + " " +
                             (dir / "o.npy").string() + " --levels 1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("missing.npy"), std::string::npos) << r.output;
}

TEST(DwtTool, RoundtripReportIsConsistent) {
  test::TempDir dir("dwt_tool_roundtrip");
  const auto in = dir / "x.npy";
  ASSERT_TRUE(write_npy(in, test::random_tensor<float>({3, 16, 16, 36}, 2)).ok());
  auto r = test::run_command(test::wtex_dwt() + " roundtrip " + in.string() +
                             " --levels 2 --axes 1,2,3 --keep 0.01,0.25,1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("(3, 16, 16, 36)"), std::string::npos) << r.output;
  const auto pos = r.output.find("max abs error ");
  ASSERT_NE(pos, std::string::npos);
  EXPECT_LT(std::stod(r.output.substr(pos + 14)), 1e-5);
  // Rows: keep kept dropped_energy squared_error psnr
  std::istringstream lines(r.output.substr(r.output.find("psnr_db")));
  std::string header;
  std::getline(lines, header);
  const double total = 3 * 16 * 16 * 36;
  for (double keep : {0.01, 0.25, 1.0}) {
    double k, kept, dropped, err;
    std::string psnr;
    ASSERT_TRUE(lines >> k >> kept >> dropped >> err >> psnr) << r.output;
    EXPECT_DOUBLE_EQ(k, keep);
    EXPECT_NEAR(kept, std::llround(keep * total), 0.5);
    EXPECT_NEAR(dropped, err, 1e-4 * std::max(1.0, err)) << r.output;
  }
}

TEST(DwtTool, RoundtripWithPaddingCropsAndNeverExceedsDroppedEnergy) {
  test::TempDir dir("dwt_tool_padding");
  const auto in = dir / "odd.npy";
  ASSERT_TRUE(write_npy(in, test::random_tensor<double>({2, 13, 11, 36}, 9)).ok());
  for (const char* pad : {"zero", "smooth"}) {
    auto r = test::run_command(test::wtex_dwt() + " roundtrip " + in.string() +
                               " --levels 2 --axes 1,2,3 --periodic-axes 3 --keep 0.1,0.5 --padding " + pad);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(std::string("padding   ") + pad + ": coefficients (2, 16, 12, 36)"), std::string::npos)
        << r.output;
    const auto pos = r.output.find("max abs error ");
    ASSERT_NE(pos, std::string::npos);
    EXPECT_LT(std::stod(r.output.substr(pos + 14)), 1e-12);
    std::istringstream lines(r.output.substr(r.output.find("psnr_db")));
    std::string header;
    std::getline(lines, header);
    for (int row = 0; row < 2; ++row) {
      double k, kept, dropped, err;
      std::string psnr;
      ASSERT_TRUE(lines >> k >> kept >> dropped >> err >> psnr) << r.output;
      // The pad region's share of the error is cropped away.
      EXPECT_LE(err, dropped * (1 + 1e-12)) << r.output;
      EXPECT_GT(err, 0.0);
    }
  }
  // Without --padding the odd axes are refused.
  auto r = test::run_command(test::wtex_dwt() + " roundtrip " + in.string() + " --levels 2 --axes 1,2,3");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("axis 1 (length 13)"), std::string::npos) << r.output;
}

// -o is the second argument under another name; --no-sync writes the same
// bytes; both forms at once are refused. float32 takes the in-place path,
// float64 the general one: the inverse of each gives the input back.
TEST(DwtTool, OutputOptionNoSyncAndBothPaths) {
  test::TempDir dir("dwt_tool_output");
  const auto in32 = dir / "x32.npy", in64 = dir / "x64.npy";
  ASSERT_TRUE(write_npy(in32, test::random_tensor<float>({2, 8, 8, 4}, 3)).ok());
  ASSERT_TRUE(write_npy(in64, test::random_tensor<double>({2, 8, 8, 4}, 3)).ok());
  const std::string flags = " --levels 2 --axes 1,2,3";
  auto read = [](const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), {});
  };
  for (const auto& in : {in32, in64}) {
    const std::string tag = in.stem().string();  // each input's own outputs: nothing is replaced
    const auto a = dir / ("a_" + tag + ".npy"), b = dir / ("b_" + tag + ".npy"), back = dir / ("back_" + tag + ".npy");
    ASSERT_EQ(test::run_command(test::wtex_dwt() + " forward " + in.string() + " " + a.string() + flags).exit_code, 0);
    auto r = test::run_command(test::wtex_dwt() + " forward " + in.string() + " -o " + b.string() + " --no-sync -v" + flags);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("write (no fsync)"), std::string::npos) << r.output;
    EXPECT_EQ(read(a), read(b));
    ASSERT_EQ(test::run_command(test::wtex_dwt() + " inverse " + a.string() + " -o " + back.string() + flags).exit_code, 0);
    auto x = read_npy(in), y = read_npy(back);
    ASSERT_TRUE(x.ok() && y.ok());
    std::visit(
        [&](const auto& tx) {
          using T = std::decay_t<decltype(tx)>;
          const auto& ty = std::get<T>(*y);
          ASSERT_EQ(tx.size(), ty.size());
          for (size_t i = 0; i < tx.size(); ++i) ASSERT_NEAR(double(tx[i]), double(ty[i]), 1e-4) << i;
        },
        *x);
  }
  auto r = test::run_command(test::wtex_dwt() + " forward " + in32.string() + " " + (dir / "c.npy").string() + " -o " +
                             (dir / "d.npy").string() + flags);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("not both"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "c.npy") || std::filesystem::exists(dir / "d.npy"));
}
