// Hold-out scoring (paper §2.2, §3.6): encode on every K-th sample of the
// first sampling axis (the turntable in turntable sessions) and score the
// samples in between, which the decoder reaches only by interpolating the
// residual between the neighbouring encoded samples.
#pragma once

#include <string>
#include <vector>

#include "common/container/metadata_section.h"
#include "common/core/result.h"
#include "common/decode/view_interpolation.h"
#include "common/session/session.h"

namespace wtex::encoder {

struct HoldoutSpec {
  int every = 0;  // 0: no hold-out; K >= 2: keep axis-0 indices divisible by K
  bool enabled() const { return every >= 2; }
  // Whether an axis-0 index is held out (not encoded).
  bool held_out(int index) const { return enabled() && index % every != 0; }
};

// Parses "every=K" (K >= 2). InvalidArgument naming the text otherwise.
Result<HoldoutSpec> parse_holdout(const std::string& text);

// The session the encoder sees: only the images whose axis-0 index is kept,
// re-indexed, with axis 0's values reduced to the kept ones. InvalidArgument
// (naming `what`) when the session has no sampling axis, when fewer than two
// samples would remain, or when a periodic axis's length is not a multiple
// of K (the kept samples would not be evenly spaced around the period).
Result<Session> holdout_training_session(const Session& full, const HoldoutSpec& spec, const std::string& what);

// For each grid point of `full` (row-major over its axes), the container grid
// samples whose blend reproduces it: itself when the container holds that
// sample, otherwise linear interpolation along every axis by value
// (view_interpolation.h; periodic axes wrap). InvalidData when the container's
// axes are not the session's axes or a subset of their values.
Result<std::vector<std::vector<decode::GridWeight>>> session_grid_weights(
    const Session& full, const std::vector<container::SamplingAxis>& container_axes, const std::string& what);

// Expands one decoded block (texels × container grid, grid fastest) to the
// session's grid with `weights` (texels × session grid, grid fastest).
void expand_to_session_grid(const std::vector<float>& block, size_t container_grid,
                            const std::vector<std::vector<decode::GridWeight>>& weights, std::vector<float>& out);

}  // namespace wtex::encoder
