// wtex-rd SESSION_DIR: rate–distortion of every method at matched ratios.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "common/cli/cli.h"
#include "common/cli/json_stamp.h"
#include "common/core/atomic_file.h"
#include "common/core/guarded_main.h"
#include "common/wavelet/transform_spec.h"
#include "encoder/rd/rd_sweep.h"
#include "encoder/rd/rd_table.h"

namespace fs = std::filesystem;

static int run_tool(int argc, char** argv) {
  CLI::App app{"wtex-rd: encode a capture session with every method at matched compression ratios and report "
               "texel-space PSNR (docs/results.md defines ratio and PSNR)."};
  std::string session, methods = "all", ratios_text = "5,10,20,35,50,100", json_out, plot_out, table_out, storage = "compact",
              decomposition = "separable";
  wtex::encoder::EncodeOptions base;
  wtex::cli::Verbosity verbosity;
  wtex::cli::add_version(app, "wtex-rd");
  app.add_option("session", session, "capture session folder")->required();
  app.add_option("--methods", methods, "comma list of wavelet-texture, model-only, image-based, eigen-texture, jpeg2000, or 'all' (with "
                 "--storage paper, 'all' is the first three: the baselines have no paper storage)")
      ->capture_default_str();
  app.add_option("--ratios", ratios_text, "target compression ratios")->capture_default_str();
  app.add_option("--storage", storage, "paper | compact (see wtex-encode --help)")->capture_default_str();
  wtex::cli::add_output(app, json_out, "write the sweep as JSON", "--json");
  app.add_option("--plot", plot_out, "write a PSNR-vs-ratio plot (PNG, via matplotlib)");
  app.add_option("--table", table_out, "write the Markdown table");
  bool force = false;
  wtex::cli::add_force(app, force, "replace the -o, --plot and --table files if they exist");
  wtex::cli::add_threads(app, base.threads);
  wtex::cli::add_verbosity(app, verbosity, "no progress lines", "also print the version and thread count");
  app.add_option("--patch-size,-m", base.sampling.patch_size, "texels per patch side m (see wtex-encode --help)")
      ->capture_default_str();
  bool image_space = false;
  app.add_flag("--image-space", image_space,
               "also score each encode in image space (wtex-eval's re-rendered input views; image sessions only)");
  app.add_option("--decomposition", decomposition, "block transform: separable | mallat (see wtex-encode --help)")
      ->capture_default_str();
  if (auto rc = wtex::cli::parse(app, "wtex-rd", argc, argv)) return *rc;
  auto fail = [](const std::string& m) { return wtex::cli::fail("wtex-rd", m); };
  // The outputs' paths, before the sweep's many encodes.
  for (const std::string& out : {json_out, plot_out, table_out})
    if (!out.empty())
      if (auto problem = wtex::cli::output_problem(out, false, force)) return fail(*problem);
  wtex::cli::announce(verbosity, "wtex-rd", base.threads);

  auto st = wtex::encoder::parse_storage(storage);
  if (!st.ok()) return fail(st.error().message());
  base.storage = st.value();
  auto dec = wtex::wavelet::parse_decomposition(decomposition);
  if (!dec.ok()) return fail(dec.error().message());
  base.transform.decomposition = dec.value();
  std::vector<wtex::encoder::MethodId> ms;
  if (methods == "all") {
    ms = {wtex::encoder::MethodId::WaveletTexture, wtex::encoder::MethodId::ImageBased, wtex::encoder::MethodId::ModelOnly};
    // The baselines have one storage of their own, compared with compact
    // storage; the paper-storage sweep is the paper's own comparison.
    if (base.storage == wtex::encoder::Storage::Compact)
      ms.insert(ms.end(), {wtex::encoder::MethodId::EigenTexture, wtex::encoder::MethodId::Jpeg2000});
  } else {
    std::stringstream ss(methods);
    for (std::string item; std::getline(ss, item, ',');) {
      auto m = wtex::encoder::parse_method(item);
      if (!m.ok()) return fail(m.error().message());
      ms.push_back(m.value());
    }
  }
  std::vector<double> ratios;
  {
    std::stringstream ss(ratios_text);
    for (std::string item; std::getline(ss, item, ',');) {
      char* end = nullptr;
      const double r = std::strtod(item.c_str(), &end);
      if (end == item.c_str() || *end != '\0' || !(r > 0)) return fail("InvalidArgument: --ratios: '" + item + "' is not a positive number");
      ratios.push_back(r);
    }
  }
  const fs::path scratch = fs::temp_directory_path() / ("wtex-rd-" + std::to_string(::getpid()));
  const bool tty = ::isatty(2);
  auto progress = [&](const std::string& stage, size_t done, size_t total) {
    if (verbosity.quiet) return;
    std::fprintf(stderr, tty ? "\r%-24s %zu/%zu   " : "%-24s %zu/%zu\n", stage.c_str(), done, total);
  };
  auto sweep = wtex::encoder::run_rd_sweep(session, ms, ratios, base, scratch, progress, image_space);
  std::error_code ec;
  fs::remove_all(scratch, ec);
  if (tty && !verbosity.quiet) std::fprintf(stderr, "\n");
  if (!sweep.ok()) return fail(sweep.error().message());
  const std::string table = wtex::encoder::rd_markdown_table(sweep.value(), ratios);
  std::printf("%s", table.c_str());
  for (const auto& p : sweep->points)
    if (!p.note.empty()) std::printf("%s at %g:1: %s\n", p.method.c_str(), p.target_ratio, p.note.c_str());
  for (const auto& p : sweep->skipped) std::printf("%s skipped: %s\n", p.method.c_str(), p.note.c_str());
  if (!table_out.empty()) {
    auto s = wtex::write_file_atomic(table_out, table);
    if (!s.ok()) return fail(s.error().message());
  }
  std::string json_path = json_out;
  if (json_path.empty() && !plot_out.empty()) json_path = (scratch.string() + ".json");
  if (!json_path.empty()) {
    nlohmann::json j = sweep->to_json();
    wtex::cli::stamp_json(j, "wtex-rd", 1, "wtex-rd");
    auto s = wtex::write_file_atomic(json_path, j.dump(2) + "\n");
    if (!s.ok()) return fail(s.error().message());
  }
  if (!plot_out.empty()) {
    const std::string cmd = std::string(WTEX_SYSTEM_PYTHON) + " " + WTEX_PLOT_SCRIPT + " '" + json_path + "' '" + plot_out + "'";
    const int rc = std::system(cmd.c_str());
    if (json_out.empty()) fs::remove(json_path, ec);
    if (rc != 0) return fail("Io: the plot script failed: " + cmd);
  }
  return 0;
}

// An escaped exception (out of host memory) is an error line, not an abort.
int main(int argc, char** argv) { return wtex::guarded_main("wtex-rd", [&] { return run_tool(argc, argv); }); }
