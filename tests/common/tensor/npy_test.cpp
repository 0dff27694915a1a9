// .npy round trips, compatibility with numpy-written files, and every reader
// error on crafted files.
#include "common/tensor/npy.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>

#include "tests/common/wavelet/test_util.h"

using namespace wtex;

namespace {

void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary);
  f << bytes;
}

// Preamble for `major` with `header` (padding and newline are the caller's).
std::string preamble(int major, const std::string& header, int minor = 0) {
  std::string out("\x93NUMPY", 6);
  out.push_back(static_cast<char>(major));
  out.push_back(static_cast<char>(minor));
  const size_t n = header.size();
  out.push_back(static_cast<char>(n & 0xFF));
  out.push_back(static_cast<char>((n >> 8) & 0xFF));
  if (major >= 2) {
    out.push_back(static_cast<char>((n >> 16) & 0xFF));
    out.push_back(static_cast<char>((n >> 24) & 0xFF));
  }
  return out + header;
}

std::string dict_file(const std::string& dict, size_t payload, int major = 1) {
  return preamble(major, dict + "    \n") + std::string(payload, '\0');
}

struct ErrorCase {
  const char* name;
  std::string bytes;
  ErrorCode code;
  const char* message_part;
};

}  // namespace

TEST(Npy, RoundTripAllRanksBothDtypes) {
  test::TempDir dir("npy_roundtrip");
  for (size_t rank = 0; rank <= 8; ++rank) {
    Shape shape;
    for (size_t a = 0; a < rank; ++a) shape.push_back(1 + (a * 7 + 2) % 4);
    const auto f = test::random_tensor<float>(shape, static_cast<uint32_t>(rank));
    const auto d = test::random_tensor<double>(shape, static_cast<uint32_t>(rank + 50));
    ASSERT_TRUE(write_npy(dir / "f.npy", f).ok());
    ASSERT_TRUE(write_npy(dir / "d.npy", d).ok());
    auto rf = read_npy_as<float>(dir / "f.npy");
    auto rd = read_npy_as<double>(dir / "d.npy");
    ASSERT_TRUE(rf.ok()) << rf.error().message();
    ASSERT_TRUE(rd.ok()) << rd.error().message();
    EXPECT_EQ(rf->shape(), shape);
    EXPECT_EQ(rf->storage(), f.storage());
    EXPECT_EQ(rd->storage(), d.storage());
  }
}

TEST(Npy, ZeroSizedArray) {
  test::TempDir dir("npy_zero");
  Tensor<float> t({3, 0, 2});
  ASSERT_TRUE(write_npy(dir / "z.npy", t).ok());
  auto r = read_npy_as<float>(dir / "z.npy");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->shape(), (Shape{3, 0, 2}));
  EXPECT_EQ(r->size(), 0u);
}

TEST(Npy, ReadsWhatNumpyWritesInVersions1To3AndNumpyReadsOurs) {
  test::TempDir dir("npy_numpy");
  const std::string script =
      "import numpy as np, sys\n"
      "d = sys.argv[1]\n"
      "x = np.arange(24, dtype=np.float32).reshape(2, 3, 4) * 0.5\n"
      "for v in [(1, 0), (2, 0), (3, 0)]:\n"
      "    with open(d + '/v%d.npy' % v[0], 'wb') as f:\n"
      "        np.lib.format.write_array(f, x, version=v)\n"
      "np.save(d + '/scalar.npy', np.float64(2.5))\n"
      "y = np.load(d + '/ours.npy')\n"
      "assert y.dtype == np.float64 and y.shape == (5, 1) and y[3, 0] == 3.0, (y.dtype, y.shape)\n";
  write_bytes(dir / "gen.py", script);
  Tensor<double> ours({5, 1}, {0, 1, 2, 3, 4});
  ASSERT_TRUE(write_npy(dir / "ours.npy", ours).ok());
  auto r = test::run_command(test::python() + " " + (dir / "gen.py").string() + " " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int v : {1, 2, 3}) {
    auto t = read_npy_as<float>(dir / ("v" + std::to_string(v) + ".npy"));
    ASSERT_TRUE(t.ok()) << t.error().message();
    EXPECT_EQ(t->shape(), (Shape{2, 3, 4}));
    for (size_t i = 0; i < 24; ++i) EXPECT_EQ((*t)[i], 0.5f * static_cast<float>(i));
  }
  auto s = read_npy_as<double>(dir / "scalar.npy");
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ(s->rank(), 0u);
  EXPECT_EQ((*s)[0], 2.5);
}

TEST(Npy, Version2HeaderFromEncoder) {
  test::TempDir dir("npy_v2");
  auto h = encode_npy_header(DType::Float64, {2, 2}, 2);
  ASSERT_TRUE(h.ok());
  EXPECT_EQ(h->size() % 64, 0u);
  std::string data(32, '\0');
  const double v[4] = {1, 2, 3, 4};
  std::memcpy(data.data(), v, 32);
  write_bytes(dir / "v2.npy", *h + data);
  auto t = read_npy_as<double>(dir / "v2.npy");
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(t->storage(), (std::vector<double>{1, 2, 3, 4}));
}

TEST(Npy, ReaderErrorsNameTheFileAndTheProblem) {
  test::TempDir dir("npy_errors");
  const std::string ok_dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2), }";
  const std::vector<ErrorCase> cases = {
      {"empty.npy", "", ErrorCode::BadMagic, "not a .npy file"},
      {"text.npy", "hello world, not numpy", ErrorCode::BadMagic, "not a .npy file"},
      {"short.npy", std::string("\x93NUMPY\x01", 7), ErrorCode::Truncated, "preamble"},
      {"v4.npy", preamble(4, ok_dict + "\n"), ErrorCode::UnsupportedVersion, "version 4.0"},
      {"minor.npy", preamble(1, ok_dict + "\n", 1), ErrorCode::UnsupportedVersion, "version 1.1"},
      {"cut_header.npy", preamble(1, ok_dict + "\n").substr(0, 40), ErrorCode::Truncated, "header"},
      {"int.npy", dict_file("{'descr': '<i4', 'fortran_order': False, 'shape': (2,), }", 8), ErrorCode::Unsupported,
       "'<i4'"},
      {"big_endian.npy", dict_file("{'descr': '>f4', 'fortran_order': False, 'shape': (2,), }", 8),
       ErrorCode::Unsupported, "'>f4'"},
      {"half.npy", dict_file("{'descr': '<f2', 'fortran_order': False, 'shape': (2,), }", 4), ErrorCode::Unsupported,
       "'<f2'"},
      {"structured.npy", dict_file("{'descr': [('a', '<f4')], 'fortran_order': False, 'shape': (2,), }", 8),
       ErrorCode::Unsupported, "structured"},
      {"fortran.npy", dict_file("{'descr': '<f4', 'fortran_order': True, 'shape': (2, 2), }", 16),
       ErrorCode::Unsupported, "Fortran"},
      {"no_shape.npy", dict_file("{'descr': '<f4', 'fortran_order': False, }", 4), ErrorCode::InvalidData,
       "lacks 'shape'"},
      {"dup.npy", dict_file("{'descr': '<f4', 'descr': '<f4', 'fortran_order': False, 'shape': (1,), }", 4),
       ErrorCode::InvalidData, "twice"},
      {"extra_key.npy", dict_file("{'descr': '<f4', 'fortran_order': False, 'shape': (1,), 'x': 1, }", 4),
       ErrorCode::InvalidData, "unexpected key 'x'"},
      {"neg_shape.npy", dict_file("{'descr': '<f4', 'fortran_order': False, 'shape': (-1,), }", 4),
       ErrorCode::InvalidData, "non-negative integers"},
      {"bad_bool.npy", dict_file("{'descr': '<f4', 'fortran_order': 0, 'shape': (1,), }", 4), ErrorCode::InvalidData,
       "True or False"},
      {"no_newline.npy", preamble(1, ok_dict + "   ") + std::string(16, '\0'), ErrorCode::InvalidData, "newline"},
      {"junk_after.npy", preamble(1, ok_dict + " x\n") + std::string(16, '\0'), ErrorCode::InvalidData, "newline"},
      {"rank9.npy", dict_file("{'descr': '<f4', 'fortran_order': False, 'shape': (1,1,1,1,1,1,1,1,1), }", 4),
       ErrorCode::LimitExceeded, "rank above 8"},
      {"huge.npy", dict_file("{'descr': '<f8', 'fortran_order': False, 'shape': (100000, 100000, 100000), }", 8),
       ErrorCode::LimitExceeded, "elements"},
      {"truncated_data.npy", dict_file(ok_dict, 15), ErrorCode::Truncated, "needs 16 data bytes"},
      {"trailing.npy", dict_file(ok_dict, 17), ErrorCode::InvalidData, "trailing"},
      {"non_ascii.npy", dict_file("{'descr': '<f4', 'fortran_order': False, 'shape': (1,), } \xff", 4),
       ErrorCode::InvalidData, "non-ASCII"},
      {"digits.npy", dict_file("{'descr': '<f4', 'fortran_order': False, 'shape': (1234567890123456789012,), }", 4),
       ErrorCode::LimitExceeded, "digits"},
  };
  for (const ErrorCase& c : cases) {
    const auto path = dir / c.name;
    write_bytes(path, c.bytes);
    auto r = read_npy(path);
    ASSERT_FALSE(r.ok()) << c.name;
    EXPECT_EQ(r.error().code(), c.code) << c.name << ": " << r.error().message();
    EXPECT_NE(r.error().message().find(c.message_part), std::string::npos) << c.name << ": " << r.error().message();
    EXPECT_NE(r.error().message().find(path.string()), std::string::npos) << c.name << ": " << r.error().message();
  }
}

TEST(Npy, HeaderLengthAboveCapIsRefusedBeforeReading) {
  test::TempDir dir("npy_cap");
  std::string big = "{'descr': '<f4', 'fortran_order': False, 'shape': (1,), }" + std::string(70000, ' ') + "\n";
  write_bytes(dir / "big_header.npy", preamble(2, big) + std::string(4, '\0'));
  auto r = read_npy(dir / "big_header.npy");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::LimitExceeded);
  NpyLimits roomy;
  roomy.max_header_bytes = 1 << 20;
  EXPECT_TRUE(read_npy(dir / "big_header.npy", roomy).ok());
}

TEST(Npy, MissingFileAndWrongDtype) {
  test::TempDir dir("npy_missing");
  auto r = read_npy(dir / "nope.npy");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::Io);
  EXPECT_NE(r.error().message().find("nope.npy"), std::string::npos);
  ASSERT_TRUE(write_npy(dir / "f.npy", Tensor<float>({2})).ok());
  auto d = read_npy_as<double>(dir / "f.npy");
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().code(), ErrorCode::Unsupported);
  EXPECT_NE(d.error().message().find("float32"), std::string::npos);
}

TEST(Npy, FailedWriteLeavesNoFile) {
  test::TempDir dir("npy_write_fail");
  const auto target = dir / "no_such_dir" / "x.npy";
  auto st = write_npy(target, Tensor<float>({4}));
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), ErrorCode::Io);
  EXPECT_FALSE(std::filesystem::exists(target));
}

TEST(TensorShape, StridesCountsAndText) {
  EXPECT_EQ(c_strides({3, 4, 5}), (std::vector<size_t>{20, 5, 1}));
  EXPECT_EQ(element_count({}), 1u);
  EXPECT_EQ(shape_to_string({}), "()");
  EXPECT_EQ(shape_to_string({5}), "(5,)");
  EXPECT_EQ(shape_to_string({3, 16}), "(3, 16)");
  auto big = checked_element_count({1u << 31, 1u << 31, 1u << 31}, SIZE_MAX, "f");
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.error().code(), ErrorCode::LimitExceeded);
  EXPECT_THROW(Tensor<float>(Shape(9, 1)), std::invalid_argument);
}

TEST(Npy, MutatedHeadersNeverCrashAndAcceptedOnesAreConsistent) {
  // Deterministic mutation sweep (run it under the asan preset to catch
  // out-of-bounds reads): byte flips, insertions, deletions and truncations.
  const std::string valid = encode_npy_header(DType::Float32, {3, 16, 16, 36}, 1).value();
  std::mt19937 rng(1);
  const char alphabet[] = "(),:' 0123456789{}TrueFalsdescr<f48\n";
  size_t accepted = 0;
  for (int it = 0; it < 20000; ++it) {
    std::string s = valid;
    const int mutations = 1 + static_cast<int>(rng() % 4);
    for (int m = 0; m < mutations; ++m) {
      const size_t pos = rng() % (s.size() + 1);
      switch (rng() % 3) {
        case 0:
          if (!s.empty()) s[pos % s.size()] = static_cast<char>(rng());
          break;
        case 1: s.insert(pos, 1, alphabet[rng() % (sizeof(alphabet) - 1)]); break;
        default:
          if (!s.empty()) s.erase(pos % s.size(), 1);
      }
    }
    if (rng() % 4 == 0) s.resize(rng() % (s.size() + 1));
    auto h = parse_npy_header(s, "mutant");
    if (!h.ok()) {
      EXPECT_NE(h.error().message().find("mutant"), std::string::npos);
      continue;
    }
    ++accepted;
    EXPECT_LE(h->shape.size(), kMaxTensorRank);
    EXPECT_LE(h->data_offset, s.size());
  }
  EXPECT_LT(accepted, 20000u);  // most mutants must be refused
}
