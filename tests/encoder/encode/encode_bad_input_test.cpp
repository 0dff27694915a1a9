#include <gtest/gtest.h>

#include <fstream>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include "common/image/exr_io.h"
#include "encode_test_util.h"

using namespace encode_test;

namespace {

fs::path copy_session(const std::string& name) {
  const fs::path src = simulated_session("sphere", sphere_scene());
  const fs::path dst = scratch_root() / ("bad_" + name);
  fs::remove_all(dst);
  fs::copy(src, dst, fs::copy_options::recursive);
  return dst;
}

void expect_clean_failure(const fs::path& session, const std::string& flags, const std::string& must_mention) {
  const fs::path out = session.parent_path() / (session.filename().string() + ".wtex");
  fs::remove(out);
  std::string log;
  const int rc = run(bin("wtex-encode").string() + " " + session.string() + " -o " + out.string() + " -q " + flags, &log);
  EXPECT_NE(rc, 0) << log;
  EXPECT_NE(log.find(must_mention), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out)) << "a failed encode left " << out;
  // No temporary file either.
  for (const auto& e : fs::directory_iterator(session.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(session.filename().string() + ".wtex.tmp"), std::string::npos);
}

// Our own writer refuses NaN, so write the hostile file with OpenEXR directly.
void write_nan_exr(const fs::path& path, int w, int h) {
  std::vector<float> px(static_cast<size_t>(w) * h * 3, std::nanf(""));
  Imf::Header header(w, h);
  for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
  Imf::FrameBuffer fb;
  for (int c = 0; c < 3; ++c)
    fb.insert(c == 0 ? "R" : c == 1 ? "G" : "B",
              Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(px.data() + c), 3 * sizeof(float), 3 * sizeof(float) * w));
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(fb);
  file.writePixels(h);
}

}  // namespace

TEST(EncodeBadInput, MissingImageNamesTheFile) {
  const fs::path s = copy_session("missing");
  const auto j = read_json(s / "session.json");
  const std::string first = j["images"][0]["file"];
  fs::remove(s / first);
  expect_clean_failure(s, "", first);
}

TEST(EncodeBadInput, NaNFilledExrIsRefused) {
  const fs::path s = copy_session("nan");
  const auto j = read_json(s / "session.json");
  const std::string first = j["images"][0]["file"];
  write_nan_exr(s / first, 160, 160);
  expect_clean_failure(s, "", first);
}

TEST(EncodeBadInput, WrongImageSizeIsRefused) {
  const fs::path s = copy_session("size");
  const auto j = read_json(s / "session.json");
  const std::string first = j["images"][0]["file"];
  wtex::ImageF img(80, 80, 3, 0.5f);
  ASSERT_TRUE(wtex::write_exr(img, s / first).ok());
  expect_clean_failure(s, "", first);
}

TEST(EncodeBadInput, ImpossibleBudgetExplainsTheLimit) {
  const fs::path s = copy_session("budget");
  expect_clean_failure(s, "--ratio 100000", "impossible budget");
}

// What needs no session is checked before the session is read: with an
// image missing as well, the error is the output path's or the budget's.
TEST(EncodeBadInput, OutputPathAndBudgetAreCheckedBeforeTheSessionIsRead) {
  const fs::path s = copy_session("checked_first");
  const auto j = read_json(s / "session.json");
  fs::remove(s / std::string(j["images"][0]["file"]));
  std::string log;
  EXPECT_EQ(run(bin("wtex-encode").string() + " " + s.string() + " -o " + s.parent_path().string() + " -q", &log), 1);
  EXPECT_NE(log.find(s.parent_path().string() + ": is a folder"), std::string::npos) << log;
  EXPECT_EQ(run(bin("wtex-encode").string() + " " + s.string() + " -o " + (s / "no_such" / "x.wtex").string() + " -q",
                &log),
            1);
  EXPECT_NE(log.find("no_such does not exist"), std::string::npos) << log;
  expect_clean_failure(s, "--ratio 0", "--ratio: must be a number above 0");
  expect_clean_failure(s, "--coefficients -5", "--coefficients: must be a number of at least 0");
}

TEST(EncodeBadInput, MissingSessionFolder) {
  expect_clean_failure(scratch_root() / "no_such_session", "", "no_such_session");
}

TEST(EncodeBadInput, AFailedEncodeKeepsThePreviousOutput) {
  const fs::path s = copy_session("keep");
  const fs::path out = s.parent_path() / "keep-previous.wtex";
  std::ofstream(out) << "previous";
  std::string log;
  // --force: the encode itself must fail (an unreachable ratio), not the
  // refusal to replace the file.
  EXPECT_NE(run(bin("wtex-encode").string() + " " + s.string() + " -o " + out.string() + " -q --force --ratio 100000",
                &log),
            0);
  EXPECT_EQ(log.find("already exists"), std::string::npos) << log;
  std::ifstream in(out);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "previous");
}
