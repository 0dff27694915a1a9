// A session folder with missing or damaged files, fed to the real
// wtex-encode: every variant must end in a named error (the file and the
// problem), exit non-zero, leave no output, and neither crash, hang nor
// allocate without bound. Random damage to session.json, the images and the
// mesh must do the same or encode cleanly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include "common/image/exr_io.h"
#include "common/session/session_io.h"
#include "tests/robustness/support/child_process.h"
#include "tests/robustness/support/small_session.h"

using namespace wtex_robust;

namespace {

// Peak memory allowed for a refused session: far above what this 48x48
// session needs (also under ASan), far below a "huge allocation".
constexpr long kMaxRssKb = 1536 * 1024;

std::string first_image(const fs::path& s) { return read_json(s / "session.json")["images"][0]["file"]; }

void truncate_file(const fs::path& p, size_t keep) {
  const std::string bytes = read_all(p);
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(std::min(keep, bytes.size())));
}

// Runs wtex-encode; returns the result after checking the rules every run
// obeys: no crash, no hang, bounded memory, and no output or temporary on
// failure.
ChildResult encode(const fs::path& session, const std::string& label) {
  const fs::path out = session.parent_path() / (session.filename().string() + ".wtex");
  fs::remove(out);
  ChildOptions opt;
  opt.timeout_s = 240;
  const auto r = run_child({tool("wtex-encode"), session.string(), "-o", out.string(), "--ratio", "10", "-q"},
                           session.parent_path() / (session.filename().string() + ".log"), opt);
  EXPECT_FALSE(r.timed_out) << label << ": wtex-encode hung";
  EXPECT_TRUE(r.exited) << label << ": wtex-encode died of signal " << r.signal << ": " << r.output;
  EXPECT_LT(r.max_rss_kb, kMaxRssKb) << label;
  if (r.exited && r.exit_code != 0) {
    EXPECT_FALSE(fs::exists(out)) << label << ": a failed encode left " << out;
    EXPECT_TRUE(entries_containing(session.parent_path(), session.filename().string() + ".wtex.tmp").empty()) << label;
  }
  return r;
}

// A damaged variant must fail and the message must name what is wrong.
void expect_named_failure(const fs::path& session, const std::string& label,
                          const std::vector<std::string>& must_mention) {
  const auto r = encode(session, label);
  ASSERT_TRUE(r.exited) << label;
  EXPECT_NE(r.exit_code, 0) << label << " was encoded: " << r.output;
  for (const std::string& m : must_mention) EXPECT_NE(r.output.find(m), std::string::npos) << label << ": " << r.output;
}

void write_exr_raw(const fs::path& path, int w, int h, float value) {
  std::vector<float> px(static_cast<size_t>(w) * h * 3, value);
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

TEST(SessionDamage, TheUndamagedSessionEncodes) {
  // The baseline: the variants below fail because of the damage alone.
  const auto r = encode(copy_of_session("intact"), "intact");
  EXPECT_TRUE(r.exited && r.exit_code == 0) << r.output;
}

TEST(SessionDamage, MissingImage) {
  const fs::path s = copy_of_session("missing_image");
  const std::string f = first_image(s);
  fs::remove(s / f);
  expect_named_failure(s, "missing image", {f, "session.json"});
}

TEST(SessionDamage, TruncatedExr) {
  const fs::path s = copy_of_session("truncated_exr");
  const std::string f = first_image(s);
  truncate_file(s / f, fs::file_size(s / f) / 2);
  expect_named_failure(s, "truncated EXR", {f});
}

TEST(SessionDamage, NaNExr) {
  const fs::path s = copy_of_session("nan_exr");
  const std::string f = first_image(s);
  write_exr_raw(s / f, 48, 48, std::nanf(""));
  expect_named_failure(s, "NaN EXR", {f, "NaN"});
}

TEST(SessionDamage, WrongImageSize) {
  const fs::path s = copy_of_session("wrong_size");
  const std::string f = first_image(s);
  write_exr_raw(s / f, 40, 48, 0.5f);
  expect_named_failure(s, "wrong size", {f, "40x48"});
}

TEST(SessionDamage, HugeDeclaredImageInATinyFile) {
  // An EXR whose header declares the largest square window allowed but holds no
  // pixels: refused before the pixels are allocated.
  const fs::path s = copy_of_session("huge_exr");
  const std::string f = first_image(s);
  write_exr_raw(s / f, 48, 48, 0.5f);
  std::string bytes = read_all(s / f);
  const size_t at = bytes.find("dataWindow");
  ASSERT_NE(at, std::string::npos);
  const size_t box = at + std::string("dataWindow").size() + 1 + std::string("box2i").size() + 1 + 4;
  const int32_t big = 8191;  // 8192 x 8192: within the pixel cap
  std::memcpy(&bytes[box + 8], &big, 4);
  std::memcpy(&bytes[box + 12], &big, 4);
  std::ofstream(s / f, std::ios::binary | std::ios::trunc) << bytes;
  // OpenEXR's own open may stop first (at its line offset table), or our
  // expansion cap does; either way a named error, with bounded memory.
  expect_named_failure(s, "huge EXR", {f});
}

TEST(SessionDamage, BrokenSessionJson) {
  const fs::path s = copy_of_session("broken_json");
  truncate_file(s / "session.json", fs::file_size(s / "session.json") / 2);
  expect_named_failure(s, "truncated session.json", {"session.json", "not valid JSON"});
  std::ofstream(s / "session.json", std::ios::trunc) << "";
  expect_named_failure(s, "empty session.json", {"session.json"});
  std::ofstream(s / "session.json", std::ios::trunc) << R"({"schema": {"name": "wavetex-session", "version": 1}, "kind": 7})";
  expect_named_failure(s, "wrong type", {"session.json", "kind"});
  fs::remove(s / "session.json");
  expect_named_failure(s, "no session.json", {"session.json"});
}

TEST(SessionDamage, MissingMesh) {
  const fs::path s = copy_of_session("missing_mesh");
  const std::string mesh = read_json(s / "session.json")["mesh"];
  fs::remove(s / mesh);
  expect_named_failure(s, "missing mesh", {mesh});
}

TEST(SessionDamage, TruncatedMesh) {
  const fs::path s = copy_of_session("truncated_mesh");
  const std::string mesh = read_json(s / "session.json")["mesh"];
  truncate_file(s / mesh, fs::file_size(s / mesh) / 3);
  expect_named_failure(s, "truncated mesh", {mesh});
}

// Random damage: truncations and byte flips of session.json, an image and
// the mesh. Each run must end in a clean success or a named failure (the
// rules of encode() above); a valid variant (a flipped digit in a number)
// may encode.
TEST(SessionDamage, RandomDamageNeverCrashes) {
  std::mt19937_64 rng(2024);
  const fs::path base = copy_of_session("random_base");
  const std::string image = first_image(base);
  const std::string mesh = read_json(base / "session.json")["mesh"];
  int refused = 0;
  for (int i = 0; i < 9; ++i) {
    const fs::path s = copy_of_session("random_" + std::to_string(i));
    const std::string file = i % 3 == 0 ? std::string("session.json") : i % 3 == 1 ? image : mesh;
    const fs::path p = s / file;
    const size_t size = fs::file_size(p);
    std::string bytes = read_all(p);
    if (i < 3) {
      bytes.resize(std::uniform_int_distribution<size_t>(0, size - 1)(rng));
    } else {
      for (int k = 0; k < 8; ++k) bytes[rng() % size] ^= static_cast<char>(1 + rng() % 255);
    }
    std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
    const auto r = encode(s, "damaged " + file + " #" + std::to_string(i));
    if (r.exited && r.exit_code != 0) {
      ++refused;
      EXPECT_NE(r.output.find(file), std::string::npos) << "the error does not name " << file << ": " << r.output;
    }
  }
  EXPECT_GT(refused, 0);
}
