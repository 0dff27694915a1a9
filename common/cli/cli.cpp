#include "common/cli/cli.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/cli/version.h"
#include "common/core/atomic_file.h"
#include "common/core/parallel.h"

namespace wtex::cli {

namespace fs = std::filesystem;

std::string version_line(const std::string& tool) {
  return tool + " " + project_version() + " (git " + git_revision() + ")";
}

void add_version(CLI::App& app, const std::string& tool) {
  app.set_version_flag("--version", version_line(tool), "print the version and git revision, then exit");
}

CLI::Option* add_output(CLI::App& app, std::string& path, const std::string& help, const std::string& aliases) {
  return app.add_option("-o,--output" + (aliases.empty() ? "" : "," + aliases), path, help);
}

CLI::Option* add_force(CLI::App& app, bool& force, const std::string& help, const std::string& aliases) {
  return app.add_flag("--force" + (aliases.empty() ? "" : "," + aliases), force, help);
}

void add_verbosity(CLI::App& app, Verbosity& v, const std::string& quiet_help, const std::string& verbose_help) {
  auto* q = app.add_flag("-q,--quiet", v.quiet, quiet_help);
  app.add_flag("-v,--verbose", v.verbose, verbose_help)->excludes(q);
}

CLI::Option* add_threads(CLI::App& app, int& threads) {
  return app.add_option("--threads", threads, "worker threads, 0 to " + std::to_string(kMaxThreads) +
                                                  " (0: WTEX_THREADS if set, else all cores)")
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
}

namespace {

// A validator accepting finite numbers for which `ok` holds.
CLI::Validator number_check(bool (*ok)(double), const std::string& want, const std::string& name) {
  return CLI::Validator(
      [ok, want](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v) || !ok(v)) return "must be " + want + ", not '" + text + "'";
        return "";
      },
      name);
}

}  // namespace

CLI::Validator positive_number() {
  return number_check([](double v) { return v > 0; }, "a number above 0", "POSITIVE");
}

CLI::Validator non_negative_number() {
  return number_check([](double v) { return v >= 0; }, "a number of at least 0", "NON-NEGATIVE");
}

namespace {

// CLI11 messages can span lines (a list of unexpected arguments): one line.
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

std::optional<int> parse(CLI::App& app, const std::string& tool, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return 0;
  } catch (const CLI::CallForVersion& e) {
    std::printf("%s\n", e.what());
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return 0;  // a CLI::Success of another kind
    std::fprintf(stderr, "%s: %s (see %s --help)\n", tool.c_str(), one_line(e.what()).c_str(), tool.c_str());
    return 1;
  }
}

void announce(const Verbosity& v, const std::string& tool, int threads) {
  if (!v.verbose) return;
  std::fprintf(stderr, "%s", version_line(tool).c_str());
  if (threads >= 0) std::fprintf(stderr, ", %d worker threads", threads > 0 ? threads : default_thread_count());
  std::fprintf(stderr, "\n");
}

int fail(const std::string& tool, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", tool.c_str(), message.c_str());
  return 1;
}

std::optional<std::string> output_problem(const std::string& path, bool is_folder, bool force) {
  if (!is_folder) {
    auto st = check_output_file(path);
    if (!st.ok()) return st.error().message();
    // symlink_status: a dangling link is an existing name too, and a rename
    // over it would replace it.
    std::error_code ec;
    if (!force && fs::exists(fs::symlink_status(path, ec)))
      return "InvalidArgument: " + path + ": already exists (pass --force to replace it)";
    return std::nullopt;
  }
  if (path.empty()) return "InvalidArgument: the output path is empty";
  std::error_code ec;
  const fs::path p = fs::absolute(fs::path(path), ec).lexically_normal();
  // The codes and the form of check_output_file's messages.
  if (fs::exists(p, ec) && !fs::is_directory(p, ec))
    return "InvalidArgument: " + path + ": is a file; give the path of a folder to create";
  if (fs::exists(p, ec) && !force) return "InvalidArgument: " + path + ": already exists (pass --force to replace it)";
  // Missing parents are created with the folder: the nearest one that
  // exists must be a folder this process can write in.
  fs::path existing = p.parent_path();
  while (!existing.empty() && !fs::exists(existing, ec) && existing != existing.root_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec)) return "Io: " + path + ": " + existing.string() + " is not a folder";
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    return "Io: " + path + ": cannot write in " + existing.string() + ": " + std::strerror(errno);
  return std::nullopt;
}

}  // namespace wtex::cli
