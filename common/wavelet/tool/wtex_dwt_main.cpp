// wtex-dwt: forward / inverse n-D Daubechies DWT of .npy tensors
// (periodization, pywt-compatible layout) and a compression round-trip report.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <sstream>

#include "common/core/guarded_main.h"
#include "common/wavelet/tool/dwt_commands.h"

namespace {

void add_common(CLI::App* cmd, wtex::wavelet::tool::CommonArgs& a, const char* input_help) {
  cmd->add_option("input", a.input, input_help)->required();
  cmd->add_option("--wavelet", a.wavelet, "db1 (haar), db2 or db4")->capture_default_str();
  cmd->add_option("--levels", a.levels, "decomposition levels on every chosen axis")->required();
  cmd->add_option("--axes", a.axes, "comma-separated axes to transform, e.g. 1,2,3 (default: all)");
  cmd->add_option("--threads", a.threads, "worker threads (0: WTEX_THREADS or all cores)")->capture_default_str();
  cmd->add_flag("--reference", a.reference, "use the plain reference transform instead of the fast one");
}

}  // namespace

static int run_tool(int argc, char** argv) {
  CLI::App app{
      "n-D Daubechies wavelet transform of .npy tensors (float32/float64).\n"
      "Periodization mode; every chosen axis must be divisible by 2^levels.\n"
      "Coefficients use the in-place Mallat layout of pywt.coeffs_to_array(pywt.wavedecn(...))."};
  app.require_subcommand(1);
  wtex::wavelet::tool::CommonArgs args;
  std::string output, keep_text = "0.01,0.05,0.25";

  CLI::App* fwd = app.add_subcommand("forward", "IN.npy -> coefficient tensor OUT.npy (same dtype)");
  add_common(fwd, args, "input tensor (.npy)");
  fwd->add_option("output", output, "coefficients (.npy)")->required();

  CLI::App* inv = app.add_subcommand("inverse", "coefficient tensor -> reconstructed tensor (same dtype)");
  add_common(inv, args, "coefficients (.npy)");
  inv->add_option("output", output, "reconstruction (.npy)")->required();

  CLI::App* rt = app.add_subcommand("roundtrip", "transform, reconstruct and report errors when keeping a fraction "
                                                 "of the largest coefficients");
  add_common(rt, args, "input tensor (.npy)");
  rt->add_option("--keep", keep_text, "comma-separated kept fractions in (0, 1]")->capture_default_str();
  rt->add_option("--padding", args.padding,
                 "zero|smooth: pad non-periodic axes to a multiple of 2^levels (default: require divisible lengths)");
  rt->add_option("--periodic-axes", args.periodic_axes, "with --padding: comma-separated axes never padded, e.g. 3");

  CLI11_PARSE(app, argc, argv);

  wtex::Status st = wtex::ok_status();
  if (fwd->parsed()) {
    st = wtex::wavelet::tool::run_forward(args, output);
  } else if (inv->parsed()) {
    st = wtex::wavelet::tool::run_inverse(args, output);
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
        std::fprintf(stderr, "wtex-dwt: --keep: '%s' is not a comma-separated list of numbers\n", keep_text.c_str());
        return 2;
      }
    }
    st = wtex::wavelet::tool::run_roundtrip(args, keeps);
  }
  if (!st.ok()) {
    std::fprintf(stderr, "wtex-dwt: %s\n", st.error().message().c_str());
    return 1;
  }
  return 0;
}

// An escaped exception (out of host memory) is an error line, not an abort.
int main(int argc, char** argv) { return wtex::guarded_main("wtex-dwt", [&] { return run_tool(argc, argv); }); }
