// wtex-inspect, run as a program: exit codes and output on good and bad files.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/container/container_layout.h"
#include "sample_container.h"

namespace fs = std::filesystem;
namespace wc = wtex::container;

namespace {

struct InspectRun {
  int exit_code = -1;
  std::string out;  // stdout, then stderr
};

InspectRun run_inspect(const std::string& args, bool merge_stderr = true) {
  std::string cmd = std::string(WTEX_BINARY_DIR "/bin/wtex-inspect ") + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  InspectRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) r.out.append(buf, n);
  int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path write_bytes(const fs::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream o(path, std::ios::binary);
  o.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path;
}

}  // namespace

TEST(WtexInspect, GoodFilePrintsSectionsAndSummaries) {
  auto dir = wtex_test::scratch_dir("inspect_good");
  auto path = write_bytes(dir / "good.wtex", wtex_test::build_bytes(wtex_test::make_sample_contents()));
  InspectRun r = run_inspect(path.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  for (const char* s : {".wtex 1.0", "metadata", "mesh: 6 vertices, 4 faces", "atlas: 8x8 texels, patch 4",
                        "diffuse: float32", "specular: simplified-torrance-sparrow", "coefficients: float32",
                        "11 blocks", "turntable (8, periodic, deg)", "OK"})
    EXPECT_NE(r.out.find(s), std::string::npos) << "missing '" << s << "' in:\n" << r.out;
  EXPECT_EQ(r.out.find("bad"), std::string::npos) << r.out;
}

TEST(WtexInspect, JsonOutputHoldsTheSameFacts) {
  auto dir = wtex_test::scratch_dir("inspect_json");
  auto bytes = wtex_test::build_bytes(wtex_test::make_sample_contents());
  auto path = write_bytes(dir / "good.wtex", bytes);
  InspectRun r = run_inspect(path.string() + " --json", /*merge_stderr=*/false);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_EQ(j["header"]["file_size"].get<uint64_t>(), bytes.size());
  ASSERT_EQ(j["sections"].size(), 6u);
  for (const auto& s : j["sections"]) EXPECT_TRUE(s["checksum_ok"].get<bool>());
  EXPECT_EQ(j["sections"][5]["type"], "coefficients");
  EXPECT_EQ(j["summary"]["mesh"]["faces"], 4);
  EXPECT_EQ(j["summary"]["coefficients"]["blocks"], 11);
  EXPECT_EQ(j["summary"]["coefficients"]["shape"], nlohmann::json({4, 4, 8, 8}));
  EXPECT_EQ(j["summary"]["atlas"]["unobserved_faces"], 1);
  EXPECT_TRUE(j["error"].is_null());
}

TEST(WtexInspect, DamagedSectionIsListedAsBadAndExitsNonZero) {
  auto dir = wtex_test::scratch_dir("inspect_bad");
  auto bytes = wtex_test::build_bytes(wtex_test::make_sample_contents());
  auto layout = wc::parse_layout(bytes, "x");
  ASSERT_TRUE(layout.ok());
  const auto* mesh = layout->find(wc::SectionType::Mesh);
  bytes[mesh->record.offset + 70] ^= 0xFF;
  auto path = write_bytes(dir / "bad.wtex", bytes);
  InspectRun r = run_inspect(path.string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("bad"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ChecksumMismatch"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("section mesh"), std::string::npos) << r.out;

  InspectRun j = run_inspect(path.string() + " --json", false);
  EXPECT_EQ(j.exit_code, 1);
  auto doc = nlohmann::json::parse(j.out, nullptr, false);
  ASSERT_FALSE(doc.is_discarded()) << j.out;
  EXPECT_FALSE(doc["ok"].get<bool>());
  EXPECT_EQ(doc["error"]["code"], "ChecksumMismatch");
  EXPECT_FALSE(doc["sections"][1]["checksum_ok"].get<bool>());
  EXPECT_TRUE(doc["sections"][0]["checksum_ok"].get<bool>());
}

TEST(WtexInspect, NotAContainerAndMissingFileExitNonZero) {
  auto dir = wtex_test::scratch_dir("inspect_notwtex");
  std::string text = "hello, not a container";
  auto path = write_bytes(dir / "text.wtex", std::vector<uint8_t>(text.begin(), text.end()));
  InspectRun r = run_inspect(path.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("BadMagic"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("text.wtex"), std::string::npos) << r.out;
  InspectRun missing = run_inspect((dir / "absent.wtex").string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.out.find("NotFound"), std::string::npos) << missing.out;
}

TEST(WtexInspect, HelpAndUsage) {
  InspectRun help = run_inspect("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--json"), std::string::npos) << help.out;
  InspectRun none = run_inspect("");
  EXPECT_NE(none.exit_code, 0);
}
