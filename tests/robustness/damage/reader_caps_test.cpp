// The caps checked before allocation (docs/security.md) and the clean-up of
// what a killed writer leaves, tested on the library functions directly.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "common/core/atomic_file.h"
#include "common/image/exr_header_check.h"
#include "common/image/image.h"
#include "common/image/png_io.h"
#include "common/mesh/gltf_io.h"
#include "common/session/session_io.h"
#include "tests/robustness/support/child_process.h"
#include "tests/support/dead_pid.h"
#include "tests/support/program_runner.h"

namespace fs = std::filesystem;

namespace {

fs::path dir_for(const std::string& name) {
  const fs::path d = wtex_test::process_scratch("wtex_caps") / name;
  fs::create_directories(d);
  return d;
}

uint32_t crc32_of(const std::string& bytes) {
  uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char c : bytes) {
    crc ^= c;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void put_be32(std::string& s, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) s[at + static_cast<size_t>(i)] = static_cast<char>((v >> (24 - 8 * i)) & 0xFF);
}

using wtex_test::dead_pid;

std::string exr_head(int32_t xmin, int32_t ymin, int32_t xmax, int32_t ymax) {
  std::string s("\x76\x2f\x31\x01\x02\x00\x00\x00", 8);
  s += std::string("dataWindow\0box2i\0", 17);
  const int32_t size = 16, box[4] = {xmin, ymin, xmax, ymax};
  s.append(reinterpret_cast<const char*>(&size), 4);
  s.append(reinterpret_cast<const char*>(box), 16);
  s.push_back('\0');
  return s;
}

}  // namespace

TEST(ReaderCaps, PngDeclaringMoreThanItsBytesCanHoldIsRefusedBeforeDecoding) {
  auto png = wtex::encode_png(wtex::ImageF(1, 1, 4, 0.5f), 16, wtex::TransferFunction::Linear, "tiny");
  ASSERT_TRUE(png.ok());
  std::string bytes = *png;
  // IHDR: length(4) "IHDR" width(4) height(4) ... CRC over type + data.
  const size_t ihdr = bytes.find("IHDR");
  ASSERT_NE(ihdr, std::string::npos);
  put_be32(bytes, ihdr + 4, 16384);
  put_be32(bytes, ihdr + 8, 16384);
  put_be32(bytes, ihdr + 17, crc32_of(bytes.substr(ihdr, 17)));
  auto r = wtex::read_png_memory(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(),
                                 wtex::TransferFunction::Linear, "bomb.png");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), wtex::ErrorCode::Truncated);
  EXPECT_NE(r.error().message().find("bomb.png"), std::string::npos);
  EXPECT_NE(r.error().message().find("cannot hold"), std::string::npos) << r.error().message();
}

TEST(ReaderCaps, PixelCountCapAppliesBelowThePerSideCap) {
  auto st = wtex::check_image_shape(wtex::kMaxImageDimension, wtex::kMaxImageDimension, 4, "big.exr");
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), wtex::ErrorCode::LimitExceeded);
  EXPECT_TRUE(wtex::check_image_shape(8192, 8192, 4, "ok.exr").ok());
}

TEST(ReaderCaps, ExrHeaderCheckRefusesHostileWindowsBeforeOpenExrSeesThem) {
  EXPECT_TRUE(wtex::check_exr_headers(exr_head(0, 0, 47, 47), "ok.exr").ok());
  for (auto head : {exr_head(0, 0, 16384, 0), exr_head(INT32_MIN, 0, INT32_MAX, 0), exr_head(5, 0, 0, 0),
                    exr_head(0, 0, 16383, 16383)}) {
    auto st = wtex::check_exr_headers(head, "hostile.exr");
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.error().code(), wtex::ErrorCode::LimitExceeded) << st.error().message();
    EXPECT_NE(st.error().message().find("hostile.exr"), std::string::npos);
  }
  const std::string full = exr_head(0, 0, 7, 7);
  for (size_t cut = 8; cut < full.size(); ++cut) {
    auto st = wtex::check_exr_headers(full.substr(0, cut), "cut.exr");
    ASSERT_FALSE(st.ok()) << cut;
    EXPECT_EQ(st.error().code(), wtex::ErrorCode::Truncated) << cut;
  }
  auto magic = wtex::check_exr_headers("not an exr file", "junk.exr");
  ASSERT_FALSE(magic.ok());
  EXPECT_EQ(magic.error().code(), wtex::ErrorCode::BadMagic);
}

TEST(ReaderCaps, ExrTooSmallForItsWindowIsRefusedBeforeAllocating) {
  // A valid 2048x2048 window in a file of a few hundred bytes (pixel data
  // cut off): refused by the expansion cap, not by an allocation failure.
  const fs::path d = dir_for("exr_small");
  ASSERT_TRUE(wtex::write_exr(wtex::ImageF(2048, 2048, 4, 0.0f), d / "full.exr", wtex::ExrCompression::Zip).ok());
  std::string bytes = wtex_robust::read_all(d / "full.exr");
  bytes.resize(2000);
  std::ofstream(d / "cut.exr", std::ios::binary) << bytes;
  auto r = wtex::read_exr(d / "cut.exr");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("cut.exr"), std::string::npos);
  EXPECT_NE(r.error().message().find("cannot hold"), std::string::npos) << r.error().message();
}

TEST(ReaderCaps, GltfNodeThatIsReachedTwiceIsRefusedNotFollowedExponentially) {
  // Node i lists node i+1 twice: 2^60 paths if the walk followed them all.
  const fs::path d = dir_for("gltf_dag");
  std::string nodes;
  for (int i = 0; i < 60; ++i) nodes += "{\"children\":[" + std::to_string(i + 1) + "," + std::to_string(i + 1) + "]},";
  nodes += "{}";
  std::ofstream(d / "dag.gltf") << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[)" << nodes << "]}";
  auto r = wtex::load_gltf(d / "dag.gltf");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), wtex::ErrorCode::InvalidData);
  EXPECT_NE(r.error().message().find("two parents"), std::string::npos) << r.error().message();
}

TEST(StaleTemporaries, NextWriteRemovesThoseOfDeadWritersOnly) {
  const fs::path d = dir_for("stale_temps");
  const fs::path target = d / "out.wtex";
  const fs::path dead = d / ("out.wtex.tmp." + std::to_string(dead_pid()));
  const fs::path alive = d / "out.wtex.tmp.1";  // pid 1 always exists
  const fs::path other = d / "other.wtex.tmp.999999";
  const fs::path not_a_pid = d / "out.wtex.tmp.backup";
  for (const auto& p : {dead, alive, other, not_a_pid}) std::ofstream(p) << "left over";
  ASSERT_TRUE(wtex::write_file_atomic(target, std::string("new")).ok());
  EXPECT_EQ(wtex_robust::read_all(target), "new");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_TRUE(fs::exists(not_a_pid));
}

TEST(StaleTemporaries, SessionWriterRemovesDeadPartialsAndRestoresAMovedAsideSession) {
  const fs::path d = dir_for("stale_sessions");
  const std::string pid = std::to_string(dead_pid());
  // A killed writer's folder, and the previous session a writer killed in
  // the middle of its two-step replace had moved aside.
  const fs::path partial = d / (".s.partial-" + pid + "-0");
  const fs::path moved = d / (".s.partial-" + pid + "-1.old");
  const fs::path live = d / ".s.partial-1-0";
  fs::create_directories(partial);
  fs::create_directories(moved);
  fs::create_directories(live);
  std::ofstream(partial / "view_00.exr") << "half written";
  std::ofstream(moved / "session.json") << "{\"previous\": true}";
  auto w = wtex::SessionWriter::begin(d / "s");
  // The restored previous session is now at the target, so a writer that
  // may not overwrite refuses; nothing of the dead writers remains.
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message().find("already exists"), std::string::npos) << w.error().message();
  EXPECT_EQ(wtex_robust::read_all(d / "s" / "session.json"), "{\"previous\": true}");
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_FALSE(fs::exists(moved));
  EXPECT_TRUE(fs::exists(live));
}
