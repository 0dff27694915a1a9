// wtex-eval OBJECT.wtex SESSION_DIR: score a container against its session.
#include <cmath>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "common/cli/cli.h"
#include "common/cli/json_stamp.h"
#include "common/core/atomic_file.h"
#include "common/core/guarded_main.h"
#include "encoder/core/evaluation.h"
#include "encoder/core/point_evaluation.h"

namespace {

int fail(const std::string& message) { return wtex::cli::fail("wtex-eval", message); }

// The report file, stamped with its schema and the tool's version.
wtex::Status write_report(const std::string& path, nlohmann::json j, const char* schema) {
  wtex::cli::stamp_json(j, schema, 1, "wtex-eval");
  return wtex::write_file_atomic(path, j.dump(2) + "\n");
}

// wtex-eval --at: one point of the sampling grid.
int evaluate_point(const std::string& container, const std::string& session, const std::string& at,
                   const std::string& images, const wtex::encoder::EvaluationOptions& o, const std::string& json_out,
                   bool quiet) {
  auto positions = wtex::encoder::parse_axis_positions(at);
  if (!positions.ok()) return fail(positions.error().message());
  wtex::encoder::PointRequest request;
  request.at = positions.value();
  request.budget = o.budget;
  request.images_dir = images;
  request.threads = o.threads;
  auto r = wtex::encoder::evaluate_at_point(container, session, request);
  if (!r.ok()) return fail(r.error().message());
  if (!json_out.empty())
    if (auto st = write_report(json_out, r->to_json(), "wtex-eval-point"); !st.ok()) return fail(st.error().message());
  if (quiet) return 0;
  std::printf("at              ");
  for (size_t a = 0; a < r->axes.size(); ++a) std::printf("%s%s=%g", a ? ", " : "", r->axes[a].c_str(), r->positions[a]);
  std::printf("%s\n", r->on_grid ? " (a grid point)" : " (between grid points)");
  if (r->on_grid)
    std::printf("PSNR (texel)    %.2f dB over %llu values\n", r->psnr_db, static_cast<unsigned long long>(r->values));
  if (!r->model_evaluated) std::printf("model           not evaluated between an image session's grid points\n");
  return 0;
}

}  // namespace

static int run_tool(int argc, char** argv) {
  CLI::App app{"wtex-eval: decode a .wtex container on the CPU and score it against the capture session it was "
               "encoded from (texel-space PSNR over every valid sample, MAX = 255 on 8-bit-scaled values)."};
  std::string container, session, json_out;
  wtex::encoder::EvaluationOptions o;
  bool per_view = false;
  wtex::cli::Verbosity verbosity;
  wtex::cli::add_version(app, "wtex-eval");
  app.add_option("container", container, ".wtex file")->required();
  app.add_option("session", session, "capture session folder")->required();
  wtex::cli::add_output(app, json_out, "write the report {schema, tool, method, ratio, bytes, psnr_db, views: [...]} as JSON to this file", "--json");
  app.add_option("--budget", o.budget, "share of each block's coefficients to decode, (0, 1]")
      ->check(CLI::Range(1e-9, 1.0))
      ->capture_default_str();
  wtex::cli::add_threads(app, o.threads);
  wtex::cli::add_verbosity(app, verbosity, "print nothing on stdout (the --output file and the exit status only)",
                           "also print the version and thread count, and the PSNR of every grid point");
  app.add_flag("--per-view", per_view, "print the PSNR of every grid point");
  std::string images;
  app.add_option("--images", images, "write every re-rendered input view to this folder (linear EXR)");
  std::string albedo_csv;
  app.add_option("--albedo-texels", albedo_csv,
                 "simulated sessions: write one CSV row per seen texel (sample counts, view and light angles, the "
                 "per-sample albedo error, true and decoded albedo) to this file");
  bool no_image = false;
  app.add_flag("--no-image-space", no_image, "skip the image-space re-rendering");
  bool force = false;
  std::string at, at_images;
  app.add_option("--at", at,
                 "NAME=VALUE[,NAME=VALUE...]: decode at one point of the sampling grid (values in the axis's units, "
                 "on a grid point or between them; axes not named stay at their first value) and, on a grid point, "
                 "score it; --json then writes that point's result");
  app.add_option("--at-images", at_images,
                 "with --at: write the decoded, model, residual (and on a grid point input) atlases there, EXR and PNG");
  std::string holdout;
  app.add_option("--holdout", holdout,
                 "every=K: the container was encoded with wtex-encode --holdout every=K; score only the samples it "
                 "left out, which it reaches by interpolating the residual between its neighbours (periodic turntable)");
  wtex::cli::add_force(app, force, "replace the --output and --albedo-texels files and the --images and --at-images "
                                   "folders if they exist");
  if (auto rc = wtex::cli::parse(app, "wtex-eval", argc, argv)) return *rc;
  wtex::cli::announce(verbosity, "wtex-eval", o.threads);
  per_view = per_view || verbosity.verbose;
  o.image_space = !no_image;
  o.render_dir = images;
  o.albedo_csv = albedo_csv;
  if (!holdout.empty()) {
    auto h = wtex::encoder::parse_holdout(holdout);
    if (!h.ok()) return fail(h.error().message());
    o.holdout = h.value();
  }
  // The output files' paths, before the decode and the scoring.
  for (const std::string& out : {json_out, albedo_csv})
    if (!out.empty())
      if (auto problem = wtex::cli::output_problem(out, false, force)) return fail(*problem);
  // Image folders are created; an existing one is written into with --force.
  for (const std::string& dir : {images, at_images})
    if (!dir.empty())
      if (auto problem = wtex::cli::output_problem(dir, true, force)) return fail(*problem);

  if (!at.empty()) return evaluate_point(container, session, at, at_images, o, json_out, verbosity.quiet);
  auto r = wtex::encoder::evaluate_container(container, session, o);
  if (!r.ok()) return fail(r.error().message());
  if (!json_out.empty())
    if (auto st = write_report(json_out, r->to_json(), "wtex-eval"); !st.ok()) return fail(st.error().message());
  if (verbosity.quiet) return 0;
  std::printf("method        %s\n", r->method.c_str());
  std::printf("bytes         %llu without the mesh (file %llu), raw %llu -> ratio %.2f:1\n",
              static_cast<unsigned long long>(r->bytes), static_cast<unsigned long long>(r->file_bytes),
              static_cast<unsigned long long>(r->raw_bytes), r->ratio);
  for (auto it = r->section_bytes.begin(); it != r->section_bytes.end(); ++it)
    std::printf("  %-12s %llu\n", it.key().c_str(), static_cast<unsigned long long>(it.value().get<uint64_t>()));
  if (r->holdout_every > 0)
    std::printf("hold-out      scoring the samples not encoded (every %d-th axis-0 sample was), by interpolation\n",
                r->holdout_every);
  std::printf("PSNR (texel)  %.3f dB over %llu samples\n", r->psnr_db, static_cast<unsigned long long>(r->valid_samples));
  if (r->image_scored) std::printf("PSNR (image)  %.3f dB over the covered pixels of the input views\n", r->psnr_image_db);
  if (r->albedo_psnr_db) {
    std::printf("albedo        %.2f dB against the session's ground-truth albedo map, over %llu seen texels\n",
                *r->albedo_psnr_db,
                static_cast<unsigned long long>(r->albedo_measured_texels + r->albedo_unmeasured_texels));
    if (r->albedo_measured_psnr_db)
      std::printf("  measured    %.2f dB over %llu texels with a lit sample the fit used\n", *r->albedo_measured_psnr_db,
                  static_cast<unsigned long long>(r->albedo_measured_texels));
    if (r->albedo_unmeasured_psnr_db)
      std::printf("  unmeasured  %.2f dB over %llu texels seen but never lit (filled from neighbours)\n",
                  *r->albedo_unmeasured_psnr_db, static_cast<unsigned long long>(r->albedo_unmeasured_texels));
  }
  if (r->model_split)
    std::printf("model alone   %.2f dB (diffuse part %.2f dB against the separated diffuse, lobe %.2f dB against "
                "the separated specular)\n",
                r->model_split->model_psnr_db, r->model_split->diffuse_psnr_db, r->model_split->specular_psnr_db);
  if (r->ground_truth.contains("specular_true"))
    std::printf("lobe          decoded %s, true %s\n", r->ground_truth["specular_decoded"].dump().c_str(),
                r->ground_truth["specular_true"].dump().c_str());
  if (per_view)
    for (const auto& v : r->views)
      std::printf("  grid %4zu view %4zu  texel %.3f dB  image %.3f dB\n", v.grid, v.view, v.psnr_db, v.psnr_image_db);
  return 0;
}

// An escaped exception (out of host memory) is an error line, not an abort.
int main(int argc, char** argv) { return wtex::guarded_main("wtex-eval", [&] { return run_tool(argc, argv); }); }
