// One encoding method (wavelet-texture, model-only, image-based and the two
// baselines) as an object over the pipeline's named stages, after pbrt-v4's
// integrators: each method is its own class (encoder/methods/), built by
// make_method(), the one place that knows them all. The pipeline
// (encoder/pipeline/encoder.cpp) runs the stages in order on one sampled
// session; a method records its own stage timings in the report.
#pragma once

#include <filesystem>

#include "common/core/result.h"
#include "encoder/core/container_assembly.h"
#include "encoder/core/encode_report.h"
#include "encoder/core/model_fit.h"
#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

// What every stage sees: the sampled session, the report it adds to, and
// who is told of progress.
struct StageContext {
  const SampledSession& session;
  EncodeReport& report;
  const EncodeObserver& observer;
};

class Method {
 public:
  virtual ~Method() = default;

  // Whether the method fits a reflection model (and so needs the cast-shadow
  // test while sampling).
  virtual bool fits_model() const = 0;

  // Stage "fit": the reflection model from the measured samples; the empty
  // model for methods without one.
  virtual Result<FittedModel> fit(const StageContext& ctx) = 0;

  // Stage "code parameters": the sections that do not depend on the
  // residual, coded as a decoder will read them.
  virtual Result<ContainerParts> code_parameters(const StageContext& ctx, const FittedModel& model) = 0;

  // Stages "residual+transform" and "select": what the method stores beyond
  // the parameters, under the budget; returns the finished file's bytes.
  virtual Result<BuiltContainer> select_residual(const StageContext& ctx, const FittedModel& model,
                                                 ContainerParts parts) = 0;

  // Stage "write": the bytes, atomically (on any error `output` is left as it
  // was); fills the report's sizes and ratio.
  virtual Status write(const StageContext& ctx, const BuiltContainer& file, const std::filesystem::path& output);
};

}  // namespace wtex::encoder
