// wtex-dwt: forward / inverse n-D Daubechies DWT of .npy tensors
// (periodization, pywt-compatible layout) and a compression round-trip report.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <sstream>

#include "common/cli/cli.h"
#include "common/core/guarded_main.h"
#include "common/wavelet/tool/dwt_commands.h"

namespace {

void add_common(CLI::App* cmd, wtex::wavelet::tool::CommonArgs& a, const char* input_help) {
  cmd->add_option("input", a.input, input_help)->required();
  cmd->add_option("--wavelet", a.wavelet, "db1 (haar), db2 or db4")->capture_default_str();
  cmd->add_option("--levels", a.levels, "decomposition levels on every chosen axis")->required();
  cmd->add_option("--axes", a.axes, "comma-separated axes to transform, e.g. 1,2,3 (default: all)");
  wtex::cli::add_threads(*cmd, a.threads);
  cmd->add_flag("--reference", a.reference, "use the plain reference transform instead of the fast one");
}

}  // namespace

static int run_tool(int argc, char** argv) {
  CLI::App app{
      "n-D Daubechies wavelet transform of .npy tensors (float32/float64).\n"
      "Periodization mode; every chosen axis must be divisible by 2^levels.\n"
      "Coefficients use the in-place Mallat layout of pywt.coeffs_to_array(pywt.wavedecn(...))."};
  app.require_subcommand(1);
  // -q/-v may come after the subcommand too.
  app.fallthrough();
  wtex::wavelet::tool::CommonArgs args;
  wtex::wavelet::tool::OutputArgs out;
  std::string output_positional, keep_text = "0.01,0.05,0.25";
  wtex::cli::Verbosity verbosity;
  bool force = false;
  wtex::cli::add_version(app, "wtex-dwt");
  wtex::cli::add_verbosity(app, verbosity, "roundtrip: print no report (the exit status only)",
                           "print the version and the seconds spent reading, transforming and writing on stderr");

  auto add_output = [&](CLI::App* cmd, const char* what) {
    cmd->add_option("output", output_positional, std::string(what) + " (.npy); or -o");
    wtex::cli::add_output(*cmd, out.path, std::string(what) + " (.npy), written atomically");
    cmd->add_flag("--no-sync", out.no_sync,
                  "do not fsync the output before renaming it into place (faster; a power cut may then leave an "
                  "empty or old file, never a partial one at the path)");
    wtex::cli::add_force(*cmd, force, "replace the output if it exists");
  };
  CLI::App* fwd = app.add_subcommand("forward", "IN.npy -> coefficient tensor OUT.npy (same dtype)");
  add_common(fwd, args, "input tensor (.npy)");
  add_output(fwd, "coefficients");

  CLI::App* inv = app.add_subcommand("inverse", "coefficient tensor -> reconstructed tensor (same dtype)");
  add_common(inv, args, "coefficients (.npy)");
  add_output(inv, "reconstruction");

  CLI::App* rt = app.add_subcommand("roundtrip", "transform, reconstruct and report errors when keeping a fraction "
                                                 "of the largest coefficients");
  add_common(rt, args, "input tensor (.npy)");
  rt->add_option("--keep", keep_text, "comma-separated kept fractions in (0, 1]")->capture_default_str();
  rt->add_option("--padding", args.padding,
                 "zero|smooth: pad non-periodic axes to a multiple of 2^levels (default: require divisible lengths)");
  rt->add_option("--periodic-axes", args.periodic_axes, "with --padding: comma-separated axes never padded, e.g. 3");

  if (auto rc = wtex::cli::parse(app, "wtex-dwt", argc, argv)) return *rc;
  wtex::cli::announce(verbosity, "wtex-dwt", args.threads);
  out.verbose = verbosity.verbose;
  args.quiet = verbosity.quiet;

  wtex::Status st = wtex::ok_status();
  if (fwd->parsed() || inv->parsed()) {
    if (!output_positional.empty() && !out.path.empty())
      return wtex::cli::fail("wtex-dwt", "give the output once: as the second argument or with -o, not both");
    if (out.path.empty()) out.path = output_positional;
    if (out.path.empty()) return wtex::cli::fail("wtex-dwt", "an output file is required (-o OUT.npy)");
    // Before the input is read and transformed.
    if (auto problem = wtex::cli::output_problem(out.path, false, force)) return wtex::cli::fail("wtex-dwt", *problem);
    st = fwd->parsed() ? wtex::wavelet::tool::run_forward(args, out) : wtex::wavelet::tool::run_inverse(args, out);
  } else {
    std::vector<double> keeps;
    std::stringstream ss(keep_text);
    std::string item;
    while (std::getline(ss, item, ',')) {
      try {
        size_t used = 0;
        keeps.push_back(std::stod(item, &used));
        if (used != item.size()) throw std::invalid_argument(item);
      } catch (const std::exception&) {
        return wtex::cli::fail("wtex-dwt", "--keep: '" + keep_text + "' is not a comma-separated list of numbers");
      }
    }
    st = wtex::wavelet::tool::run_roundtrip(args, keeps);
  }
  if (!st.ok()) return wtex::cli::fail("wtex-dwt", st.error().message());
  return 0;
}

// An escaped exception (out of host memory) is an error line, not an abort.
int main(int argc, char** argv) { return wtex::guarded_main("wtex-dwt", [&] { return run_tool(argc, argv); }); }
