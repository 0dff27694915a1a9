// wtex-bench: sweeps that drive the project's programs and report what they
// measure. One subcommand so far:
//   wtex-bench accuracy-time SESSION_DIR --out DIR [--scene SCENE.json] [--quick] ...
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/accuracy_time/accuracy_time.h"
#include "common/cli/cli.h"
#include "common/core/guarded_main.h"

namespace {

namespace fs = std::filesystem;

// The folder this executable lives in: where the other programs are built.
fs::path own_bin_dir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : self.parent_path();
}

}  // namespace

static int run_tool(int argc, char** argv) {
  CLI::App app{"wtex-bench: sweeps over the project's programs (run as subprocesses)"};
  app.require_subcommand(1);
  app.fallthrough();  // -q/-v after the subcommand too
  wtex::cli::Verbosity verbosity;
  wtex::cli::add_version(app, "wtex-bench");
  wtex::cli::add_verbosity(app, verbosity, "no progress lines", "also print the version on stderr");
  auto* at = app.add_subcommand(
      "accuracy-time",
      "Vary one knob at a time around the default encode/decode setting and measure texel- and image-space PSNR "
      "(wtex-eval), container bytes, encode seconds (wtex-encode --timings), GPU decode ms per new view and frame ms "
      "(wtex-view --headless --timings). Writes per knob a CSV, a Markdown table and a PNG plot, all.csv, the Pareto "
      "front and report.md (see docs/accuracy-vs-time.md).");
  wtex::bench::AccuracyTimeOptions o;
  std::string session, out, scene, work, bin_dir, doc, knobs;
  at->add_option("session", session, "capture session folder (holds session.json)")->required();
  wtex::cli::add_output(*at, out, "output folder for the CSVs, tables, plots and report.md (created)", "--out")
      ->required();
  bool force = false;
  wtex::cli::add_force(*at, force, "write into an existing output folder, replacing the files of the same names");
  at->add_option("--scene", scene,
                 "the scene the session was simulated from; enables the effects knob (variants re-simulated)");
  at->add_flag("--quick", o.quick, "smoke test: one non-default value per knob, three ratios");
  at->add_option("--knobs", knobs,
                 "comma list of knobs to run (budget, budget-prefix, wavelet, levels, patch-size, storage, precision, "
                 "specular, fit-iterations, effects); default all");
  at->add_option("--target-db", o.target_db, "PSNR of the question 'fastest setting that still gives D dB'")
      ->capture_default_str();
  at->add_option("--width", o.measure.view_width, "wtex-view frame width")->capture_default_str();
  at->add_option("--height", o.measure.view_height, "wtex-view frame height")->capture_default_str();
  at->add_option("--frames", o.measure.view_frames, "new views per wtex-view run (median reported; >= 2)")
      ->capture_default_str();
  wtex::cli::add_threads(*at, o.measure.threads)->description("--threads for wtex-simulate/encode/eval (0: theirs, all cores)");
  at->add_option("--interreflection-samples", o.measure.interreflection_samples,
                 "bounce rays per pixel of the 'scene + interreflection' variant")
      ->capture_default_str();
  at->add_flag("--validation", o.measure.validation, "run wtex-view with the Vulkan validation layer (slower)");
  at->add_option("--device", o.measure.device, "wtex-view --device");
  at->add_option("--bin-dir", bin_dir, "folder with wtex-simulate, wtex-encode, wtex-eval, wtex-view (default: "
                                       "wtex-bench's own)");
  at->add_option("--work", work, "scratch folder for containers, logs and variant sessions (kept); default a "
                                 "temporary folder, removed at the end");
  at->add_flag("--keep-work", o.keep_work, "keep the default temporary work folder");
  at->add_option("--time-limit", o.time_limit_min,
                 "minutes; settings not started by then are listed as not run (0: no limit). Settings run round by "
                 "round (default, then one value per knob, ...), so every knob is covered first")
      ->capture_default_str();
  at->add_flag("--keep-going", o.keep_going,
               "record a failed program in its row (table, CSV) and go on, instead of stopping at the first failure");
  at->add_option("--doc", doc, "also replace the generated section of this Markdown file (between "
                               "<!-- accuracy-time:begin --> and <!-- accuracy-time:end -->)");
  if (auto rc = wtex::cli::parse(app, "wtex-bench", argc, argv)) return *rc;
  wtex::cli::announce(verbosity, "wtex-bench", o.measure.threads);
  // The output folder before the sweep: created, or with --force written into.
  if (auto problem = wtex::cli::output_problem(out, true, force)) return wtex::cli::fail("wtex-bench", *problem);

  if (o.measure.view_frames < 2) {
    std::fprintf(stderr, "wtex-bench: --frames must be at least 2\n");
    return 1;
  }
  if (o.measure.view_width < 1 || o.measure.view_height < 1) {
    std::fprintf(stderr, "wtex-bench: --width and --height must be positive\n");
    return 1;
  }
  const fs::path bin = bin_dir.empty() ? own_bin_dir() : fs::path(bin_dir);
  o.measure.programs = {bin / "wtex-simulate", bin / "wtex-encode", bin / "wtex-eval", bin / "wtex-view"};
  o.measure.session = session;
  o.measure.scene = scene;
  o.measure.work = work;
  o.out = out;
  o.doc = doc;
  o.python = WTEX_SYSTEM_PYTHON;
  o.plot_script = WTEX_ACCURACY_PLOT_SCRIPT;
  for (size_t a = 0; a < knobs.size();) {
    const size_t b = std::min(knobs.find(',', a), knobs.size());
    if (b > a) o.knobs.push_back(knobs.substr(a, b - a));
    a = b + 1;
  }
  auto progress = [&verbosity](const std::string& line) {
    if (verbosity.quiet) return;
    std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
  };
  auto r = wtex::bench::run_accuracy_time(o, progress);
  if (!r) {
    std::fprintf(stderr, "wtex-bench: %s\n", r.error().message().c_str());
    return 1;
  }
  std::printf("%zu settings (%zu failed, %zu not run) in %.1f min; wrote %zu files under %s\n", r->settings, r->failed,
              r->not_run, r->wall_seconds / 60, r->written.size(), out.c_str());
  return 0;
}

// An escaped exception (out of host memory) is an error line, not an abort.
int main(int argc, char** argv) { return wtex::guarded_main("wtex-bench", [&] { return run_tool(argc, argv); }); }
