// Which texel samples an image session yields (texel_sampler.h) and how the
// images are reduced before sampling (holdout.h).
#pragma once

#include "encoder/core/holdout.h"

namespace wtex::encoder {

struct SamplingOptions {
  int patch_size = 16;             // m: texels per patch side
  bool shadow_test = true;         // trace cast-shadow rays (the fits leave shadowed samples out)
  float min_cos_view = 0.15f;      // samples seen more grazingly are not measured (texel_sampler.h)
  float depth_tolerance_px = 2.0f; // footprint depth test (texel_sampler.h)
  // Encode-side hold-out: sample only the kept images (holdout.h). The
  // evaluator samples the full session and interpolates instead.
  HoldoutSpec holdout;
};

}  // namespace wtex::encoder
