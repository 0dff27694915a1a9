// Preparing a texel session for the encoder's stages: the one square patch
// as a one-face "mesh" (a parallelogram, atlas face flag kFaceSquarePatch)
// at the origin with normal +z, the sampling grid of its axes, the
// direction of the view and of the light at every grid point, and the
// tensor streamed from its file (texel_stream.h).
#pragma once

#include "encoder/core/session_sampling.h"

namespace wtex::encoder {

// Fills everything but the images, depth maps and shadow masks (a texel
// session has none). InvalidArgument when the patch is not square, not
// options.patch_size on a side or not RGB; errors name session.json.
Status prepare_texel_session(SampledSession& s, const SamplingOptions& options, int threads);

}  // namespace wtex::encoder
