#include "common/cli/json_stamp.h"

#include <gtest/gtest.h>

#include "common/cli/version.h"

namespace {

TEST(JsonStamp, AddsSchemaAndToolVersionAndKeepsTheRest) {
  nlohmann::json j = {{"psnr_db", 37.5}};
  wtex::cli::stamp_json(j, "wtex-eval", 3, "wtex-eval");
  EXPECT_EQ(j["schema"]["name"], "wtex-eval");
  EXPECT_EQ(j["schema"]["version"], 3);
  EXPECT_EQ(j["tool"]["name"], "wtex-eval");
  const std::string v = j["tool"]["version"];
  EXPECT_EQ(v, std::string(WTEX_PROJECT_VERSION) + " (git " + wtex::cli::git_revision() + ")");
  EXPECT_EQ(j["psnr_db"], 37.5);
}

TEST(JsonStamp, VersionLineNamesTheTool) {
  EXPECT_EQ(wtex::cli::version_line("wtex-dwt"),
            std::string("wtex-dwt ") + WTEX_PROJECT_VERSION + " (git " + wtex::cli::git_revision() + ")");
  EXPECT_STRNE(wtex::cli::git_revision(), "");
}

}  // namespace
