// Compact storage under --ratio R: the split of raw / R between the coded
// albedo and the residual coefficients that gives the best PSNR at those
// bytes (docs/encoder.md, "Budgets"). For each albedo step tried, the
// residual threshold that fills the rest of the budget is found on the
// serialized file (size_fit.h). The steps are compared by their PSNR moved
// to the target's bytes (psnr_at_target), taken as unimodal over the steps,
// so the walk goes from the middle candidate towards the better neighbour
// until it stops improving. A step after the first searches against the
// best fit so far (SizeRival) and stops after one build when estimated to
// lose.
#pragma once

#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "encoder/budget/size_fit.h"

namespace wtex::encoder {

struct ByteSplitProblem {
  const PassContext* passes = nullptr;       // its residual context reads *residual_albedo
  std::vector<glm::vec3>* residual_albedo = nullptr;  // set to each candidate's decoded albedo
  const wavelet::MagnitudeHistogram* histogram = nullptr;  // of the first candidate's residual: seeds the search
  double ratio = 0;                          // R, for messages
  SizeSearch size;                           // target raw / R, tolerance, coding, trace
  // Albedo steps, finest first, and the one the walk starts from. One step
  // and no albedo (image-based coding) is a plain size fit.
  std::vector<float> albedo_steps;
  size_t first_step = 0;
  bool has_albedo = true;
  // The parameter sections coded at an albedo step.
  std::function<Result<ContainerParts>(float albedo_step)> code_parameters;
  // The coded albedo's bytes at the finest step when the caller has them
  // (the parameters coded before the search are that step's); 0: coded here.
  uint64_t finest_albedo_bytes = 0;
};

struct ByteSplit {
  CompactFit fit;        // the winner, coefficients attached
  BuiltContainer file;   // its bytes at the file's zstd level
  double psnr_per_log_bytes = 0;  // the slope the walk compared steps with (psnr_at_target); 0: none measured
};

// A PSNR measured at `coef_bytes` of coefficients, moved along
// `psnr_per_log_bytes` (dPSNR / d ln bytes) to `room`, the coefficient bytes
// the target leaves. The walk compares albedo steps there: a search lands
// anywhere inside the size tolerance, and ±1.5% of the bytes is about
// ±0.05 dB on fish, as much as neighbouring steps differ. Compared as
// measured, the walk followed where each search happened to land. The
// measured PSNR when the slope is unknown (0).
double psnr_at_target(double psnr_db, double coef_bytes, double room, double psnr_per_log_bytes);

// "impossible budget" (InvalidArgument) when no albedo step fits.
Result<ByteSplit> solve_byte_split(const ByteSplitProblem& problem, int& iterations);

// The albedo steps the byte split tries, finest first (1/255 … 512/255), or
// `fixed_step` alone when it is set (> 0).
std::vector<float> albedo_step_candidates(float fixed_step);

// Where the walk starts: the middle candidate (16/255), or the only one.
inline size_t first_albedo_step(const std::vector<float>& steps) { return steps.size() / 2; }

}  // namespace wtex::encoder
