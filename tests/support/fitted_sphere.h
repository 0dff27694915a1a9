// The sphere scene (sphere_scene.h) simulated by wtex-simulate into a
// per-process scratch folder, sampled at one patch size and fitted: the
// encoder-stage tests that need a real session, a model and a residual.
#pragma once

#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include "encoder/core/model_fit.h"
#include "encoder/core/session_sampling.h"
#include "tests/support/program_runner.h"
#include "tests/support/sphere_scene.h"

namespace wtex_test {

struct FittedSphere {
  std::unique_ptr<wtex::encoder::SampledSession> session;
  wtex::encoder::FittedModel model;
  wtex::encoder::EncodeOptions options;  // with the patch size sampled at
};

// Throws on a failed simulation, sampling or fit (tests call it from a static initializer).
inline FittedSphere simulate_fitted_sphere(const std::string& scratch_prefix, const SphereSceneSize& size,
                                           int patch_size) {
  namespace fs = std::filesystem;
  FittedSphere out;
  const fs::path dir = process_scratch(scratch_prefix);
  std::ofstream(dir / "scene.json") << sphere_scene_json(size).dump();
  std::string log;
  const std::string cmd = program("wtex-simulate").string() + " " + (dir / "scene.json").string() + " -o " +
                          (dir / "session").string() + " --quiet";
  if (run_program(cmd, dir, &log) != 0) throw std::runtime_error("wtex-simulate: " + log);
  out.options.sampling.patch_size = patch_size;
  auto sampled = wtex::encoder::sample_session(dir / "session", out.options.sampling, 2);
  if (!sampled.ok()) throw std::runtime_error(sampled.error().message());
  out.session = std::move(sampled.value());
  wtex::encoder::EncodeReport report;
  auto fitted = wtex::encoder::fit_reflection_model(*out.session, out.options.fit, 2, report);
  if (!fitted.ok()) throw std::runtime_error(fitted.error().message());
  out.model = std::move(fitted.value());
  return out;
}

}  // namespace wtex_test
