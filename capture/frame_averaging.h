// One shot: drop the frames that may predate the scene or the settings,
// then average K frames in linear light. Averaging after linearization is
// what makes the mean radiometric (the mean of gamma-encoded codes is not
// the code of the mean radiance).
#pragma once

#include <cstddef>
#include <string>

#include "capture/frame_decoder.h"
#include "capture/frame_source.h"
#include "capture/response_curve.h"
#include "common/image/image.h"

namespace wtex::capture {

struct AveragedFrames {
  ImageF image;               // linear RGB, mean of `frames` frames
  int frames = 0;
  int dropped = 0;            // damaged frames skipped (driver flag, corrupt JPEG)
  size_t clipped_pixels = 0;  // largest count over the frames of pixels at the top code
};

// Discards `discard` frames, then averages `count` good frames. Damaged
// frames (InvalidData from the source or the decoder) are skipped, at most
// `count` + 8 of them; any other error ends the shot.
Result<AveragedFrames> average_frames(FrameSource& source, FrameDecoder& decoder, const ResponseCurve& response,
                                      int discard, int count, const std::string& what);

}  // namespace wtex::capture
