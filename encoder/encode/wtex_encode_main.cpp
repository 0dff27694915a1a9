// wtex-encode SESSION_DIR -o OBJECT.wtex: the wavelet-texture encoder.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "common/cli/cli.h"
#include "common/cli/interrupt_cleanup.h"
#include "common/cli/json_stamp.h"
#include "common/core/allocator_tuning.h"
#include "common/core/atomic_file.h"
#include "common/core/guarded_main.h"
#include "common/core/progress_bar.h"
#include "encoder/core/texel_density.h"
#include "encoder/pipeline/encoder.h"
#ifdef WTEX_HAVE_MPI
#include "encoder/encode/mpi_cluster.h"
#endif

namespace {

void print_report(const wtex::encoder::EncodeReport& r, int processes) {
  std::printf("method            %s (storage %s)\n", r.method.c_str(), r.storage.c_str());
  if (processes > 1) std::printf("processes         %d (MPI; each sampled its share of the faces)\n", processes);
  std::printf("faces             %zu, grid points %zu, valid texel samples %llu\n", r.faces, r.grid_points,
              static_cast<unsigned long long>(r.valid_samples));
  if (r.sample_store == "disk")
    std::printf("sample store      disk (%.1f MB temporary file, deleted)\n", static_cast<double>(r.sample_file_bytes) / 1e6);
  if (r.masked_samples > 0)
    std::printf("masked samples    %llu (not finite in the texel tensor: filled, not scored)\n",
                static_cast<unsigned long long>(r.masked_samples));
  if (r.specular.samples > 0)
    std::printf("specular lobe     K_s = (%.4f, %.4f, %.4f), sigma = %.4f rad, %d LM iterations, rms %.5f -> %.5f%s%s\n",
                r.specular.ks.r, r.specular.ks.g, r.specular.ks.b, r.specular.sigma, r.specular.iterations,
                r.specular.initial_rms, r.specular.final_rms, r.specular.note.empty() ? "" : "  note: ",
                r.specular.note.c_str());
  if (r.coefficients_total > 0)
    std::printf("coefficients      %llu of %llu kept (%.3f%%)\n", static_cast<unsigned long long>(r.coefficients_kept),
                static_cast<unsigned long long>(r.coefficients_total),
                100.0 * static_cast<double>(r.coefficients_kept) / static_cast<double>(r.coefficients_total));
  std::printf("bytes             %llu (file %llu incl. mesh), raw %llu -> ratio %.2f:1\n",
              static_cast<unsigned long long>(r.container_bytes), static_cast<unsigned long long>(r.file_bytes),
              static_cast<unsigned long long>(r.raw_bytes), r.ratio);
  std::printf("PSNR (texel)      %.2f dB\n", r.psnr_texel_db);
  if (!r.budget_note.empty()) std::printf("note              %s\n", r.budget_note.c_str());
  double total = 0;
  for (const auto& s : r.stages) {
    std::printf("  %-26s %8.3f s\n", s.stage.c_str(), s.seconds);
    total += s.seconds;
  }
  std::printf("  %-26s %8.3f s\n", "total", total);
}

// Rank 0's collectives against the encode's own wall time.
void print_collectives(const wtex::encoder::CollectiveStats& cs, const wtex::encoder::EncodeReport& r) {
  double total = 0;
  for (const auto& s : r.stages) total += s.seconds;
  // total > 0 for any encode that ran its stages; the guard keeps 0 / 0 out.
  const double share = total > 0 ? 100.0 * cs.seconds / total : 0.0;
  std::printf("collectives       %llu on rank 0: %.2f MB sent, %.2f MB received, %.3f s (%.1f%% of the stages, "
              "waiting for slower processes included)\n",
              static_cast<unsigned long long>(cs.calls), static_cast<double>(cs.bytes_sent) / 1e6,
              static_cast<double>(cs.bytes_received) / 1e6, cs.seconds, share);
}

}  // namespace

// encode_session, with host memory running out in one process of several
// an error like any other: it must reach the others through a collective
// (an exception would unwind into MPI_Finalize while they wait). One
// process leaves std::bad_alloc to guarded_main, which adds its hint.
static wtex::Result<wtex::encoder::EncodeReport> encode_guarded(const std::string& session_dir,
                                                                const std::string& output,
                                                                const wtex::encoder::EncodeOptions& o,
                                                                const wtex::encoder::EncodeObserver& observer,
                                                                const wtex::encoder::Cluster* cluster) {
  if (!cluster) return wtex::encoder::encode_session(session_dir, output, o, observer);
  try {
    return wtex::encoder::encode_session(session_dir, output, o, observer, cluster);
  } catch (const std::bad_alloc&) {
    return wtex::make_error(wtex::ErrorCode::OutOfMemory, "out of host memory (std::bad_alloc) in this process");
  }
}

// Under mpirun or srun: the launch's processes, else none (one process).
static wtex::Result<std::unique_ptr<wtex::encoder::Cluster>> start_cluster(int* argc, char*** argv) {
#ifdef WTEX_HAVE_MPI
  if (wtex::encoder::launched_by_mpi()) {
    auto c = wtex::encoder::MpiCluster::start(argc, argv);
    if (!c.ok()) return c.error();
    return std::unique_ptr<wtex::encoder::Cluster>(std::move(c.value()));
  }
#else
  (void)argc;
  (void)argv;
#endif
  return std::unique_ptr<wtex::encoder::Cluster>();
}

static int run_tool(int argc, char** argv) {
  // Before the first large allocation; a refusal only costs page faults.
  (void)wtex::keep_freed_memory_for_reuse();
  auto started = start_cluster(&argc, &argv);
  if (!started.ok()) return wtex::cli::fail("wtex-encode", started.error().message());
  const std::unique_ptr<wtex::encoder::Cluster> cluster = std::move(started.value());
  // Rank 0 alone prints progress, the report and errors, and writes files.
  const bool lead = !cluster || cluster->rank() == 0;
  const int processes = cluster ? cluster->size() : 1;
  CLI::App app{"wtex-encode: compress a capture session into a .wtex container (Wavelet-Texture method)."};
  std::string session_dir, output, timings, method = "wavelet-texture", storage = "compact", wavelet = "db2",
                                            padding = "zero", specular = "torrance-sparrow",
                                            decomposition = "separable";
  double ratio = 0, psnr = 0;
  long long coefficients = -1;
  wtex::encoder::EncodeOptions o;
  wtex::cli::Verbosity verbosity;
  bool no_shadow_test = false;
  bool force = false;
  std::string holdout;
  std::string sample_store = "auto";
  std::string texel_density = "fixed";
  app.add_option("session", session_dir, "capture session folder (holds session.json)")->required();
  wtex::cli::add_version(app, "wtex-encode");
  wtex::cli::add_output(app, output, "output .wtex file (written atomically)")->required();
  auto* r = app.add_option("--ratio", ratio,
                           "budget: compression ratio R > 0 (raw 8-bit texel samples / container bytes without the "
                           "mesh); the default budget, 20, when no budget is given")
                ->check(wtex::cli::positive_number());
  auto* p = app.add_option("--psnr", psnr, "budget: PSNR target in dB (> 0) over the valid texel samples (met within --psnr-tolerance)")
                ->check(wtex::cli::positive_number());
  auto* c = app.add_option("--coefficients", coefficients, "budget: number of wavelet coefficients to keep (>= 0)")
                ->check(wtex::cli::non_negative_number());
  r->excludes(p)->excludes(c);
  p->excludes(c);
  app.add_option("--psnr-tolerance", o.search.psnr_tolerance_db, "allowed PSNR overshoot for --psnr, dB (> 0)")
      ->check(wtex::cli::positive_number())
      ->capture_default_str();
  app.add_option("--method", method,
                 "wavelet-texture | model-only | image-based | eigen-texture (per-triangle PCA baseline; --ratio or "
                 "--coefficients = eigen-vectors) | jpeg2000 (OpenJPEG per view baseline; --ratio)")->capture_default_str();
  app.add_option("--storage", storage,
                 "compact (lossy db2-coded albedo, quantized coefficients context-coded by a range coder; with --ratio the bytes are split "
                 "between albedo and residual for the best PSNR) | paper (1-byte albedo, 1-byte K_s, 4-byte sigma, "
                 "4-byte coefficients)")
      ->capture_default_str();
  app.add_option("--albedo-step", o.search.albedo_step,
                 "compact: albedo quantization step in albedo units (0: chosen by the byte split for --ratio, 1/255 "
                 "otherwise)")
      ->capture_default_str();
  app.add_option("--size-tolerance", o.search.size_tolerance, "compact --ratio: allowed relative miss of raw / R")
      ->capture_default_str();
  app.add_option("--compact-step", o.search.compact_step_factor,
                 "compact: residual quantization step as a multiple of the selection threshold, in (0, 2] "
                 "(docs/results.md, \"Quantization step\")")
      ->capture_default_str();
  app.add_option_function<std::string>(
         "--coefficient-coder",
         [&o](const std::string& coder) { o.search.zstd_coefficients = coder == "zstd"; },
         "compact: entropy coder of the residual coefficients: context (a range coder with subband and "
         "cross-channel contexts, docs/container.md 2.6.2) | zstd (varints in one zstd frame, 2.6.1; for "
         "comparisons)")
      ->check(CLI::IsMember({"context", "zstd"}))
      ->default_str("context");
  auto* patch_size = app.add_option("--patch-size,-m", o.sampling.patch_size, "texels per patch side m (--texel-density fixed)")
                ->capture_default_str();
  auto* density = app.add_option("--texel-density", texel_density,
                 "fixed (every face an m x m patch, -m) | auto (each face's side a power of two in 2..32 from the "
                 "pixels it covers in its best view, --texels-per-pixel; wavelet-texture, image-based "
                 "and model-only)")
      ->capture_default_str()
      ->excludes(patch_size);
  auto* texels_per_pixel =
      app.add_option("--texels-per-pixel", o.sampling.texels_per_pixel,
                     "--texel-density auto: used texels per pixel of a face's best view")
          ->check(CLI::Range(wtex::encoder::kMinTexelsPerPixel, wtex::encoder::kMaxTexelsPerPixel))
          ->capture_default_str()
          ->needs(density);
  app.add_option("--wavelet", wavelet, "db1 | db2 | db4")->capture_default_str();
  app.add_option("--levels", o.transform.levels, "decomposition levels per axis (capped by what each axis allows)")->capture_default_str();
  app.add_option("--padding", padding, "padding of non-periodic sampling axes: zero | smooth")->capture_default_str();
  app.add_option("--decomposition", decomposition,
                 "block transform: separable (2-D over the patch x 1-D/n-D over the sampling axes; the runtime decodes a "
                 "view in O(entries) plus one 2-D inverse per patch) | mallat (non-standard n-D over all axes)")
      ->capture_default_str();
  app.add_option("--specular", specular, "none | torrance-sparrow (eq. 13) | torrance-sparrow-full (eq. 9)")
      ->capture_default_str();
  app.add_option("--fit-iterations", o.fit.iterations, "Levenberg-Marquardt iterations of the lobe fit")->capture_default_str();
  app.add_flag("--no-shadow-test", no_shadow_test, "do not leave cast-shadowed samples out of the fits");
  app.add_option("--holdout", holdout,
                 "every=K: encode only every K-th sample of the first sampling axis (the turntable), so that wtex-eval "
                 "--holdout every=K can score the others through interpolation");
  app.add_option("--sample-store", sample_store,
                 "where the valid samples wait between the passes: memory | disk (a temporary file in $TMPDIR, "
                 "deleted on any exit; the same output, for objects whose samples do not fit in memory) | auto (disk "
                 "when texels x grid points x 36 bytes exceeds 2 GiB)")
      ->capture_default_str();
  wtex::cli::add_threads(app, o.threads);
  app.add_option("--timings", timings, "write per-stage timings and the report as JSON");
  wtex::cli::add_force(app, force, "replace the output and --timings files if they exist");
  wtex::cli::add_verbosity(app, verbosity, "no progress output", "print every step of the budget search on stderr");
  if (auto rc = wtex::cli::parse(app, "wtex-encode", argc, argv)) return *rc;
  if (lead) wtex::cli::announce(verbosity, "wtex-encode", o.threads);

  auto fail = [lead](const std::string& msg) { return lead ? wtex::cli::fail("wtex-encode", msg) : 1; };
  // The outputs' paths, before minutes of work.
  for (const std::string& out : {output, timings})
    if (!out.empty())
      if (auto problem = wtex::cli::output_problem(out, false, force)) return fail(*problem);
  auto m = wtex::encoder::parse_method(method);
  if (!m.ok()) return fail(m.error().message());
  o.method = m.value();
  auto st = wtex::encoder::parse_storage(storage);
  if (!st.ok()) return fail(st.error().message());
  o.storage = st.value();
  auto w = wtex::wavelet::parse_wavelet(wavelet);
  if (!w.ok()) return fail(w.error().message());
  o.transform.wavelet = w.value();
  auto pad = wtex::wavelet::parse_padding(padding);
  if (!pad.ok()) return fail(pad.error().message());
  o.transform.padding = pad.value();
  auto dec = wtex::wavelet::parse_decomposition(decomposition);
  if (!dec.ok()) return fail(dec.error().message());
  o.transform.decomposition = dec.value();
  auto sp = wtex::encoder::parse_specular_model(specular);
  if (!sp.ok()) return fail(sp.error().message());
  o.fit.specular = sp.value();
  auto td = wtex::encoder::parse_texel_density(texel_density);
  if (!td.ok()) return fail(td.error().message());
  o.sampling.texel_density = td.value();
  if (*texels_per_pixel && td.value() != wtex::encoder::TexelDensity::Auto)
    return fail("--texels-per-pixel applies to --texel-density auto only");
  auto ss = wtex::encoder::parse_sample_storage(sample_store);
  if (!ss.ok()) return fail(ss.error().message());
  o.sampling.sample_store = ss.value();
  o.sampling.shadow_test = !no_shadow_test;
  if (!holdout.empty()) {
    auto h = wtex::encoder::parse_holdout(holdout);
    if (!h.ok()) return fail(h.error().message());
    o.sampling.holdout = h.value();
  }
  if (*p) o.budget = {wtex::encoder::Budget::Kind::Psnr, psnr};
  else if (*c) o.budget = {wtex::encoder::Budget::Kind::Coefficients, static_cast<double>(coefficients)};
  else o.budget = {wtex::encoder::Budget::Kind::Ratio, *r ? ratio : 20.0};

  // Ctrl-C or a kill during the encode: the staged container is removed.
  wtex::cli::install_interrupt_cleanup("wtex-encode");
  wtex::ProgressBar bar(stderr, !verbosity.quiet && lead);
  wtex::encoder::EncodeObserver observer;
  observer.progress = [&](const std::string& stage, size_t done, size_t total) { bar.update(stage, done, total); };
  if (verbosity.verbose && lead)
    observer.trace = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  auto report = encode_guarded(session_dir, output, o, observer, cluster.get());
  bar.finish();
  if (!report.ok()) {
    wtex::Error e = report.error();
    // A failure of this process alone: the others learn of it in their
    // next collective, and every process returns the same error.
    if (cluster && !cluster->agreed(e)) e = cluster->fail(e);
    return fail(e.message());
  }
  if (!lead) return 0;
  print_report(report.value(), processes);
  const wtex::encoder::CollectiveStats cs = cluster ? cluster->stats() : wtex::encoder::CollectiveStats{};
  if (processes > 1) print_collectives(cs, report.value());
  if (!timings.empty()) {
    nlohmann::json j = report->to_json();
    if (processes > 1)
      j["mpi"] = {{"processes", processes},
                  {"collectives", cs.calls},
                  {"bytes_sent", cs.bytes_sent},
                  {"bytes_received", cs.bytes_received},
                  {"collective_seconds", cs.seconds}};
    wtex::cli::stamp_json(j, "wtex-encode-timings", 1, "wtex-encode");
    auto s = wtex::write_file_atomic(timings, j.dump(2) + "\n");
    if (!s.ok()) return fail(s.error().message());
  }
  return 0;
}

// An escaped exception (out of host memory) is an error line, not an abort.
int main(int argc, char** argv) { return wtex::guarded_main("wtex-encode", [&] { return run_tool(argc, argv); }); }
