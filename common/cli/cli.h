// The command-line conventions every wavetex program follows (docs/cli.md):
//   --version          prints "TOOL VERSION (git REV)" and exits 0;
//   -o, --output PATH  the output, checked before any work (check_output);
//   --force            replace an output (file or folder) that already exists;
//   -q/--quiet, -v/--verbose  less or more on stderr (they exclude each other);
//   --threads N        worker threads, 0 = all cores, negative refused;
//   a parser error prints "TOOL: MESSAGE (see TOOL --help)" on one line and
//   exits 1, like every other failure.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace wtex::cli {

// The largest --threads accepted: far above any machine the tools run on,
// low enough that a typo (100000) is an error rather than a thread storm.
constexpr int kMaxThreads = 1024;

struct Verbosity {
  bool quiet = false;
  bool verbose = false;
};

// --version on `app` (the top level; a subcommand inherits nothing).
void add_version(CLI::App& app, const std::string& tool);
// -o/--output, plus any extra comma-separated names kept as aliases
// (e.g. "--out"); `help` says what is written there.
CLI::Option* add_output(CLI::App& app, std::string& path, const std::string& help,
                        const std::string& aliases = "");
CLI::Option* add_force(CLI::App& app, bool& force, const std::string& help, const std::string& aliases = "");
void add_verbosity(CLI::App& app, Verbosity& v, const std::string& quiet_help, const std::string& verbose_help);
CLI::Option* add_threads(CLI::App& app, int& threads);

// Validators with short messages ("must be a number above 0, not '-5'")
// rather than CLI11's ranges, which print the largest double in full.
CLI::Validator positive_number();
CLI::Validator non_negative_number();

// Parses argv. nullopt: go on. A value: the exit status to return now (0
// after --help or --version, 1 after a parser error, printed as one line).
std::optional<int> parse(CLI::App& app, const std::string& tool, int argc, char** argv);

// With --verbose, "TOOL VERSION (git REV)" and the thread count (when the
// tool has --threads: pass threads >= 0) on stderr, so that a log records
// exactly which build ran how.
void announce(const Verbosity& v, const std::string& tool, int threads = -1);

// "TOOL: MESSAGE" on stderr; returns 1.
int fail(const std::string& tool, const std::string& message);

// Whether `path` can take the tool's output, before the work: not a folder,
// in a folder that exists and is writable, and without `force` not there
// already (docs/cli.md: nothing is replaced without --force). With
// `is_folder` the output is a folder to create (with any missing parents):
// it must not be a file, without `force` must not exist already, and its
// nearest existing parent must be a writable folder. Errors name the path
// and the problem.
std::optional<std::string> output_problem(const std::string& path, bool is_folder = false, bool force = false);

}  // namespace wtex::cli
