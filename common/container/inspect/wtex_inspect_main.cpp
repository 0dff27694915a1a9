// wtex-inspect FILE.wtex [--json]: prints a container's header, its sections
// (with checksum status) and a summary of every known section. A damaged or
// invalid file prints what could be read, then the named error, and exits 1.
#include <iostream>

#include <CLI/CLI.hpp>

#include "common/container/container_layout.h"
#include "common/container/container_reader.h"
#include "common/container/container_report.h"
#include "common/cli/cli.h"
#include "common/cli/json_stamp.h"
#include "common/core/atomic_file.h"
#include "common/core/guarded_main.h"

namespace wc = wtex::container;

static int run_tool(int argc, char** argv) {
  CLI::App app{"Print the header, sections and section summaries of a .wtex container"};
  std::string path;
  std::string output;
  bool as_json = false;
  bool force = false;
  wtex::cli::Verbosity verbosity;
  wtex::cli::add_version(app, "wtex-inspect");
  app.add_option("file", path, "the .wtex container to inspect")->required();
  app.add_flag("--json", as_json, "print the report as JSON (with its schema and the tool's version)");
  wtex::cli::add_output(app, output, "write the report to this file instead of stdout");
  wtex::cli::add_force(app, force, "replace the --output file if it exists");
  wtex::cli::add_verbosity(app, verbosity, "print no report, only an error line: the exit status says whether the file is valid",
                           "also print the version on stderr");
  if (auto rc = wtex::cli::parse(app, "wtex-inspect", argc, argv)) return *rc;
  if (!output.empty())
    if (auto problem = wtex::cli::output_problem(output, false, force)) return wtex::cli::fail("wtex-inspect", *problem);
  wtex::cli::announce(verbosity, "wtex-inspect");

  auto emit = [&](nlohmann::json report) {
    const int status = report["ok"].get<bool>() ? 0 : 1;
    if (!report["error"].is_null()) std::cerr << report["error"]["message"].get<std::string>() << "\n";
    if (verbosity.quiet) return status;
    if (as_json) wtex::cli::stamp_json(report, "wtex-inspect", 1, "wtex-inspect");
    const std::string text = as_json ? report.dump(2) + "\n" : wc::format_report_text(report);
    if (output.empty()) {
      std::cout << text;
      return status;
    }
    if (auto st = wtex::write_file_atomic(output, text); !st.ok()) return wtex::cli::fail("wtex-inspect", st.error().message());
    return status;
  };

  auto bytes = wc::read_container_bytes(path);
  if (!bytes) return emit(wc::describe_container(path, nullptr, nullptr, &bytes.error()));
  // First the structure with checksums only reported, so a damaged section is
  // listed as "bad" rather than hiding the whole table.
  auto layout = wc::parse_layout(*bytes, path, wc::ChecksumPolicy::Report);
  if (!layout) return emit(wc::describe_container(path, nullptr, nullptr, &layout.error()));
  auto view = wc::parse_container(*bytes, path);
  if (!view) return emit(wc::describe_container(path, &*layout, nullptr, &view.error()));
  return emit(wc::describe_container(path, &view->layout, &*view, nullptr));
}

// An escaped exception (out of host memory) is an error line, not an abort.
int main(int argc, char** argv) { return wtex::guarded_main("wtex-inspect", [&] { return run_tool(argc, argv); }); }
