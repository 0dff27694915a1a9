// Every program, run for real: --version names the tool, the project version
// and the git revision; an unknown option and a bad output path each give
// one "TOOL: ..." line and exit 1, the output path checked before any input
// is read (the inputs here do not exist, so a later check would complain
// about them instead); a negative --threads is refused the same way.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/support/program_runner.h"

namespace {

namespace fs = std::filesystem;

struct ToolRun {
  int status = -1;
  std::string output;  // stdout + stderr
};

fs::path scratch() { return wtex_test::process_scratch("wtex_cli_conventions"); }

ToolRun run(const std::string& tool, const std::vector<std::string>& args) {
  std::string cmd = wtex_test::program(tool).string();
  for (const std::string& a : args) cmd += " '" + a + "'";
  ToolRun r;
  r.status = wtex_test::run_program(cmd, scratch(), &r.output);
  return r;
}

size_t lines(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// What each tool is given to reach its output check: inputs that do not
// exist, the bad output last. Folder tools get an existing file as output.
struct Tool {
  std::string name;
  std::vector<std::string> before_output;  // subcommand and inputs
  bool writes_folder = false;
  std::vector<std::string> after_output = {};
  bool has_threads = true;
};

// The name of an existing output the tool accepts but for its existence:
// wtex-view and wtex-export check the extension too.
std::string existing_output_name(const Tool& t) {
  if (t.name == "wtex-view") return "existing.png";
  if (t.name == "wtex-export") return "existing.glb";
  return "existing-" + t.name;
}

std::vector<Tool> tools() {
  return {
      {"wtex-simulate", {"missing-scene.json"}, true},
      {"wtex-encode", {"missing-session"}},
      {"wtex-eval", {"missing.wtex", "missing-session"}},
      {"wtex-rd", {"missing-session"}},
      {"wtex-dwt", {"forward", "missing.npy"}, false, {"--levels", "1"}},
      {"wtex-inspect", {"missing.wtex"}, false, {}, false},
      {"wtex-view", {"missing.wtex", "--headless"}, false, {}, false},
      {"wtex-capture", {"--calibration", "missing.json", "--mesh", "missing.gltf"}, true, {}, false},
      {"wtex-bench", {"accuracy-time", "missing-session"}, true},
      {"wtex-export", {"missing.wtex"}, false, {}, false},
  };
}

bool built(const Tool& t) { return fs::exists(wtex_test::program(t.name)); }

TEST(CliConventions, VersionNamesToolVersionAndRevision) {
  for (const Tool& t : tools()) {
    if (!built(t)) continue;
    const ToolRun r = run(t.name, {"--version"});
    EXPECT_EQ(r.status, 0) << t.name << ": " << r.output;
    EXPECT_EQ(r.output.rfind(t.name + " " + WTEX_PROJECT_VERSION + " (git ", 0), 0u) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
  }
}

TEST(CliConventions, UnknownOptionIsOneLineAndExitOne) {
  for (const Tool& t : tools()) {
    if (!built(t)) continue;
    // The required arguments given, so that the unknown option is the error.
    std::vector<std::string> args = t.before_output;
    args.insert(args.end(), {"-o", (scratch() / "unused").string()});
    args.insert(args.end(), t.after_output.begin(), t.after_output.end());
    args.push_back("--no-such-option");
    const ToolRun r = run(t.name, args);
    EXPECT_EQ(r.status, 1) << t.name << ": " << r.output;
    EXPECT_EQ(r.output.rfind(t.name + ": ", 0), 0u) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find("--no-such-option"), std::string::npos) << r.output;
  }
}

TEST(CliConventions, BadOutputPathIsRefusedBeforeTheInputsAreRead) {
  // ".png": wtex-view checks the image format of the name first.
  const fs::path folder = scratch() / "a-folder.png";
  const fs::path file = scratch() / "a-file";
  fs::create_directories(folder);
  std::ofstream(file) << "not a folder\n";
  for (const Tool& t : tools()) {
    if (!built(t)) continue;
    const fs::path bad = t.writes_folder ? file : folder;
    std::vector<std::string> args = t.before_output;
    args.insert(args.end(), {"-o", bad.string()});
    args.insert(args.end(), t.after_output.begin(), t.after_output.end());
    const ToolRun r = run(t.name, args);
    EXPECT_EQ(r.status, 1) << t.name << ": " << r.output;
    EXPECT_EQ(r.output.rfind(t.name + ": ", 0), 0u) << r.output;
    EXPECT_NE(r.output.find(bad.string() + ": is a "), std::string::npos) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
    // Nothing was written beside it.
    EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 0) << t.name;
  }
}

// Nothing is replaced without --force: an existing output (a folder for the
// folder tools, else a file) is refused before the inputs are read, and
// left as it was. (That every tool takes --force: VerboseNamesTheBuildFirst;
// that it lets the work replace the output: KillEncode.*, WtexViewGovernor.*,
// EncodeBadInput.AFailedEncodeKeepsThePreviousOutput, AccuracyTimeQuick.*.)
TEST(CliConventions, ExistingOutputNeedsForce) {
  for (const Tool& t : tools()) {
    if (!built(t)) continue;
    const fs::path existing = scratch() / existing_output_name(t);
    if (t.writes_folder) {
      fs::create_directories(existing);
    } else {
      std::ofstream(existing) << "previous\n";
    }
    std::vector<std::string> args = t.before_output;
    args.insert(args.end(), {"-o", existing.string()});
    args.insert(args.end(), t.after_output.begin(), t.after_output.end());
    const ToolRun r = run(t.name, args);
    EXPECT_EQ(r.status, 1) << t.name << ": " << r.output;
    EXPECT_EQ(r.output, t.name + ": InvalidArgument: " + existing.string() +
                            ": already exists (pass --force to replace it)\n")
        << t.name;
    if (!t.writes_folder) {
      std::ifstream in(existing);
      EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "previous\n") << t.name;
    }
  }
}

TEST(CliConventions, NegativeThreadsAreRefused) {
  for (const Tool& t : tools()) {
    if (!built(t) || !t.has_threads) continue;
    std::vector<std::string> args = t.before_output;
    args.insert(args.end(), {"-o", (scratch() / "x").string(), "--threads", "-1"});
    args.insert(args.end(), t.after_output.begin(), t.after_output.end());
    const ToolRun r = run(t.name, args);
    EXPECT_EQ(r.status, 1) << t.name << ": " << r.output;
    EXPECT_EQ(r.output.rfind(t.name + ": --threads", 0), 0u) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
  }
}

// -v names the build before anything else; the run then fails on the
// missing input, as it would without -v. --force is given too: every tool
// takes it (a parser error would come before the version line).
TEST(CliConventions, VerboseNamesTheBuildFirst) {
  for (const Tool& t : tools()) {
    if (!built(t)) continue;
    std::vector<std::string> args = t.before_output;
    args.insert(args.end(), {"-o", (scratch() / "verbose-out").string(), "-v", "--force"});
    args.insert(args.end(), t.after_output.begin(), t.after_output.end());
    const ToolRun r = run(t.name, args);
    EXPECT_EQ(r.status, 1) << t.name << ": " << r.output;
    EXPECT_EQ(r.output.rfind(t.name + " " + WTEX_PROJECT_VERSION + " (git ", 0), 0u) << r.output;
    EXPECT_EQ(r.output.find("worker threads") != std::string::npos, t.has_threads) << r.output;
  }
}

TEST(CliConventions, HelpListsTheCommonOptions) {
  for (const Tool& t : tools()) {
    if (!built(t)) continue;
    const ToolRun top = run(t.name, {"--help"});
    EXPECT_EQ(top.status, 0) << t.name;
    for (const char* o : {"--version", "-q,--quiet", "-v,--verbose"})
      EXPECT_NE(top.output.find(o), std::string::npos) << t.name << " lacks " << o;
    // -o lives on the subcommand of the tools that have them.
    const bool sub = t.name == "wtex-dwt" || t.name == "wtex-bench";
    const ToolRun help = sub ? run(t.name, {t.before_output[0], "--help"}) : top;
    EXPECT_NE(help.output.find("-o,--output"), std::string::npos) << t.name << ": " << help.output;
  }
}

TEST(CliConventions, EncodeRefusesNonsenseBudgetsAndNamesItsDefault) {
  for (const std::vector<std::string>& budget : {std::vector<std::string>{"--coefficients", "-5"},
                                                 {"--ratio", "0"}, {"--ratio", "-3"}, {"--psnr", "-1"}}) {
    std::vector<std::string> args = {"missing-session", "-o", (scratch() / "x.wtex").string()};
    args.insert(args.end(), budget.begin(), budget.end());
    const ToolRun r = run("wtex-encode", args);
    EXPECT_EQ(r.status, 1) << budget[0] << " " << budget[1] << ": " << r.output;
    EXPECT_EQ(r.output.rfind("wtex-encode: " + budget[0] + ": must be a number", 0), 0u) << r.output;
    EXPECT_FALSE(fs::exists(scratch() / "x.wtex"));
  }
  const ToolRun help = run("wtex-encode", {"--help"});
  EXPECT_NE(help.output.find("the default budget, 20"), std::string::npos) << help.output;
}

TEST(CliConventions, ViewKeepsOutAsAliasAndCaptureOverwrite) {
  const fs::path folder = scratch() / "alias.png";
  fs::create_directories(folder);
  const ToolRun view = run("wtex-view", {"missing.wtex", "--headless", "--out", folder.string()});
  EXPECT_EQ(view.status, 1) << view.output;
  EXPECT_NE(view.output.find(folder.string() + ": is a folder"), std::string::npos) << view.output;
  if (!fs::exists(wtex_test::program("wtex-capture"))) return;
  // --overwrite is --force: an existing session folder may then be replaced,
  // so the check goes on to the missing calibration.
  const ToolRun cap = run("wtex-capture", {"-o", folder.string(), "--overwrite", "--calibration", "missing.json",
                                       "--mesh", "missing.gltf"});
  EXPECT_EQ(cap.status, 1) << cap.output;
  EXPECT_NE(cap.output.find("missing.json"), std::string::npos) << cap.output;
  const ToolRun refused = run("wtex-capture", {"-o", folder.string(), "--calibration", "missing.json", "--mesh", "m.gltf"});
  EXPECT_NE(refused.output.find("already exists (pass --force"), std::string::npos) << refused.output;
}

}  // namespace

namespace {

// An existing session folder: refused, naming the flag that replaces it
// (it once said "pass overwrite").
TEST(CliConventions, SimulateRefusesAnExistingFolderNamingForce) {
  const fs::path dir = scratch() / "existing-session";
  fs::create_directories(dir);
  const ToolRun r = run("wtex-simulate", {"missing-scene.json", "-o", dir.string()});
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(dir.string() + ": already exists (pass --force to replace it)"), std::string::npos)
      << r.output;
}

}  // namespace
