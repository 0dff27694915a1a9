// wtex-dwt forward/inverse against PyWavelets' wavedecn/waverecn in
// periodization mode, through real .npy files, ranks 1-6, both dtypes.
#include <gtest/gtest.h>

#include "common/tensor/npy.h"
#include "tests/common/wavelet/test_util.h"

using namespace wtex;

namespace {

struct Case {
  Shape shape;
  std::string axes;
  int levels;
  const char* wavelet;
};

const Case kCases[] = {
    {{32}, "0", 3, "db2"},
    {{16, 36}, "0,1", 2, "db4"},
    {{4, 8, 12}, "1,2", 2, "db1"},
    {{3, 16, 16, 36}, "1,2,3", 2, "db2"},
    {{2, 8, 4, 8, 16}, "0,1,3,4", 1, "db4"},
    {{2, 4, 8, 4, 2, 8}, "1,2,3,5", 2, "db2"},
    {{2, 4, 8, 4, 2, 8}, "0,1,2,3,4,5", 1, "db1"},
};

template <typename T>
void check(const Case& c, const test::TempDir& dir, uint32_t seed) {
  const std::string tag = std::string(sizeof(T) == 4 ? "f4_" : "f8_") + std::to_string(seed);
  const auto in = dir / ("in_" + tag + ".npy"), ours = dir / ("ours_" + tag + ".npy"),
             theirs = dir / ("theirs_" + tag + ".npy"), ours_inv = dir / ("ours_inv_" + tag + ".npy"),
             theirs_inv = dir / ("theirs_inv_" + tag + ".npy");
  const auto x = test::random_tensor<T>(c.shape, seed);
  ASSERT_TRUE(write_npy(in, x).ok());
  const std::string flags =
      std::string(" --wavelet ") + c.wavelet + " --levels " + std::to_string(c.levels) + " --axes " + c.axes;
  const std::string script = std::string(WTEX_SOURCE_DIR) + "/tests/common/wavelet/pywt_reference.py";
  auto r = test::run_command(test::wtex_dwt() + " forward " + in.string() + " " + ours.string() + flags);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_command(test::python() + " " + script + " forward " + in.string() + " " + theirs.string() + flags);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto a = read_npy_as<T>(ours), b = read_npy_as<T>(theirs);
  ASSERT_TRUE(a.ok()) << a.error().message();
  ASSERT_TRUE(b.ok()) << b.error().message();
  const double tol = test::rel_tol<T>() * test::max_abs(*b);
  EXPECT_LE(test::max_abs_diff(*a, *b), tol) << shape_to_string(c.shape) << " forward " << flags;

  // Inverse of pywt's coefficients, by both.
  r = test::run_command(test::wtex_dwt() + " inverse " + theirs.string() + " " + ours_inv.string() + flags);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_command(test::python() + " " + script + " inverse " + theirs.string() + " " + theirs_inv.string() + flags);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto ai = read_npy_as<T>(ours_inv), bi = read_npy_as<T>(theirs_inv);
  ASSERT_TRUE(ai.ok()) << ai.error().message();
  ASSERT_TRUE(bi.ok()) << bi.error().message();
  EXPECT_LE(test::max_abs_diff(*ai, *bi), test::rel_tol<T>() * test::max_abs(*bi))
      << shape_to_string(c.shape) << " inverse " << flags;
  EXPECT_LE(test::max_abs_diff(*ai, x), test::rel_tol<T>() * test::max_abs(x));
}

}  // namespace

TEST(PywtAgreement, ForwardAndInverseFloat32) {
  test::TempDir dir("pywt_agreement_f4");
  uint32_t seed = 100;
  for (const Case& c : kCases) check<float>(c, dir, seed++);
}

TEST(PywtAgreement, ForwardAndInverseFloat64) {
  test::TempDir dir("pywt_agreement_f8");
  uint32_t seed = 200;
  for (const Case& c : kCases) check<double>(c, dir, seed++);
}

TEST(PywtAgreement, ReferenceImplementationToo) {
  test::TempDir dir("pywt_agreement_ref");
  const auto x = test::random_tensor<double>({3, 16, 16, 36}, 7);
  const auto in = dir / "in.npy", ours = dir / "ours.npy", theirs = dir / "theirs.npy";
  ASSERT_TRUE(write_npy(in, x).ok());
  const std::string flags = " --wavelet db2 --levels 2 --axes 1,2,3";
  auto r = test::run_command(test::wtex_dwt() + " forward --reference " + in.string() + " " + ours.string() + flags);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_command(test::python() + " " + WTEX_SOURCE_DIR + "/tests/common/wavelet/pywt_reference.py forward " +
                        in.string() + " " + theirs.string() + flags);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto a = read_npy_as<double>(ours), b = read_npy_as<double>(theirs);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_LE(test::max_abs_diff(*a, *b), 1e-12 * test::max_abs(*b));
}
