// wtex-simulate SCENE.json -o SESSION_DIR: renders a scene into a capture
// session (docs/scene.md, docs/session.md).
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "common/cli/cli.h"
#include "common/core/guarded_main.h"
#include "simulate/scene_parse.h"
#include "simulate/simulate.h"

static int run_tool(int argc, char** argv) {
  CLI::App app{
      "Render a scene (docs/scene.md) into a capture session (docs/session.md) with known ground truth.\n"
      "Only the effects the scene lists are computed; rays, BRDF evaluations and time per stage are printed\n"
      "and written to SESSION_DIR/simulate_stats.json.",
      "wtex-simulate"};
  std::string scene_path, out_dir;
  uint64_t seed = 1;
  int threads = 0;
  wtex::cli::Verbosity verbosity;
  bool force = false;
  wtex::cli::add_version(app, "wtex-simulate");
  app.add_option("scene", scene_path, "Scene file (JSON)")->required();
  wtex::cli::add_output(app, out_dir, "Session folder to create")->required();
  app.add_option("--seed", seed, "Seed of every random effect (noise, jitter, bounce rays, response)");
  wtex::cli::add_threads(app, threads);
  wtex::cli::add_verbosity(app, verbosity, "No progress output and no summary",
                           "Also print the version and thread count on stderr");
  wtex::cli::add_force(app, force, "Replace SESSION_DIR if it already holds a session");
  if (auto rc = wtex::cli::parse(app, "wtex-simulate", argc, argv)) return *rc;
  // The output folder, before the scene is read and rendered.
  if (auto problem = wtex::cli::output_problem(out_dir, true, force)) return wtex::cli::fail("wtex-simulate", *problem);
  wtex::cli::announce(verbosity, "wtex-simulate", threads);
  const bool quiet = verbosity.quiet;

  auto scene = wtex::sim::parse_scene(scene_path);
  if (!scene.ok()) {
    std::fprintf(stderr, "wtex-simulate: %s\n", scene.error().message().c_str());
    return 1;
  }
  wtex::sim::SimulateOptions options;
  options.out_dir = out_dir;
  options.seed = seed;
  options.threads = threads;
  options.quiet = quiet;
  options.overwrite = force;
  wtex::sim::SimulateStats stats;
  const wtex::Status st = wtex::sim::simulate(scene.value(), options, stats);
  if (!st.ok()) {
    std::fprintf(stderr, "wtex-simulate: %s\n", st.error().message().c_str());
    return 1;
  }
  if (!quiet) std::printf("wrote %s\n%s", out_dir.c_str(), stats.summary().c_str());
  return 0;
}

// An escaped exception (out of host memory) is an error line, not an abort.
int main(int argc, char** argv) { return wtex::guarded_main("wtex-simulate", [&] { return run_tool(argc, argv); }); }
