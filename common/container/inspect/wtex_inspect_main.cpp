// wtex-inspect FILE.wtex [--json]: prints a container's header, its sections
// (with checksum status) and a summary of every known section. A damaged or
// invalid file prints what could be read, then the named error, and exits 1.
#include <iostream>

#include <CLI/CLI.hpp>

#include "common/container/container_layout.h"
#include "common/container/container_reader.h"
#include "common/container/container_report.h"
#include "common/core/guarded_main.h"

namespace wc = wtex::container;

static int run_tool(int argc, char** argv) {
  CLI::App app{"Print the header, sections and section summaries of a .wtex container"};
  std::string path;
  bool as_json = false;
  app.add_option("file", path, "the .wtex container to inspect")->required();
  app.add_flag("--json", as_json, "print the report as JSON on stdout");
  CLI11_PARSE(app, argc, argv);

  auto emit = [&](const nlohmann::json& report) {
    if (as_json) std::cout << report.dump(2) << "\n";
    else std::cout << wc::format_report_text(report);
    if (!report["error"].is_null()) std::cerr << report["error"]["message"].get<std::string>() << "\n";
    return report["ok"].get<bool>() ? 0 : 1;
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
