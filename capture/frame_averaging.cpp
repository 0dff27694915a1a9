// Discard, decode, linearize and average (see frame_averaging.h).
#include "capture/frame_averaging.h"

#include <algorithm>

namespace wtex::capture {

Result<AveragedFrames> average_frames(FrameSource& source, FrameDecoder& decoder, const ResponseCurve& response,
                                      int discard, int count, const std::string& what) {
  for (int i = 0; i < discard; ++i) {
    auto f = source.next_frame();
    if (!f && f.error().code() != ErrorCode::InvalidData) return f.error();
  }
  AveragedFrames out;
  std::vector<double> sum;
  const int max_dropped = count + 8;
  while (out.frames < count) {
    auto raw = source.next_frame();
    Result<ImageF> img = raw ? decoder.decode(raw->data(), raw->size(), what + " frame " + std::to_string(out.frames))
                             : Result<ImageF>(raw.error());
    if (!img) {
      if (img.error().code() != ErrorCode::InvalidData && img.error().code() != ErrorCode::Truncated) return img.error();
      if (++out.dropped > max_dropped)
        return make_error(ErrorCode::InvalidData, what + ": " + std::to_string(out.dropped) +
                                                      " damaged frames in a row; last: " + img.error().message());
      continue;
    }
    out.clipped_pixels = std::max(out.clipped_pixels, response.linearize(&*img));
    if (sum.empty()) {
      sum.assign(img->data.size(), 0.0);
      out.image = ImageF(img->width, img->height, img->channels);
    }
    for (size_t k = 0; k < sum.size(); ++k) sum[k] += img->data[k];
    ++out.frames;
  }
  // count >= 1 (checked by the caller's option parsing), so frames >= 1.
  const double inv = 1.0 / static_cast<double>(out.frames);
  for (size_t k = 0; k < sum.size(); ++k) out.image.data[k] = static_cast<float>(sum[k] * inv);
  return out;
}

}  // namespace wtex::capture
