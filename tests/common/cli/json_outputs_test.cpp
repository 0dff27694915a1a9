// The JSON files the tools write start with their schema and the version of
// the tool that wrote them: wtex-encode --timings, wtex-eval -o, wtex-inspect
// --json, wtex-simulate's simulate_stats.json (one small session, encoded once).
#include <gtest/gtest.h>

#include "tests/robustness/support/small_session.h"

using namespace wtex_robust;

namespace {

void expect_stamp(const nlohmann::json& j, const std::string& schema, const std::string& tool) {
  ASSERT_TRUE(j.contains("schema")) << j.dump();
  EXPECT_EQ(j["schema"]["name"], schema);
  EXPECT_GE(j["schema"]["version"].get<int>(), 1);
  EXPECT_EQ(j["tool"]["name"], tool);
  EXPECT_EQ(j["tool"]["version"].get<std::string>().rfind(std::string(WTEX_PROJECT_VERSION) + " (git ", 0), 0u);
}

TEST(ToolJson, EveryReportCarriesItsSchemaAndTheToolVersion) {
  const fs::path session = small_session();
  expect_stamp(read_json(session / "simulate_stats.json"), "wtex-simulate-stats", "wtex-simulate");
  const fs::path c = scratch() / "o.wtex", timings = scratch() / "t.json", eval = scratch() / "e.json";
  const fs::path inspect = scratch() / "i.json";
  auto r = run_child({tool("wtex-encode"), session.string(), "-o", c.string(), "--ratio", "10", "-q", "--timings",
                      timings.string()},
                     scratch() / "encode.log");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_stamp(read_json(timings), "wtex-encode-timings", "wtex-encode");
  r = run_child({tool("wtex-eval"), c.string(), session.string(), "-o", eval.string(), "-q", "--no-image-space"},
                scratch() / "eval.log");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_stamp(read_json(eval), "wtex-eval", "wtex-eval");
  EXPECT_TRUE(r.output.empty()) << "-q printed: " << r.output;
  r = run_child({tool("wtex-inspect"), c.string(), "--json", "-o", inspect.string()}, scratch() / "inspect.log");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_stamp(read_json(inspect), "wtex-inspect", "wtex-inspect");
}

}  // namespace
