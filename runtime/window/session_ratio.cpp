#include "runtime/window/session_ratio.h"

#include "encoder/core/decoded_model.h"
#include "encoder/core/session_sampling.h"
#include "runtime/texel_patch_frame.h"

namespace wtex::runtime::window {

Result<uint64_t> session_raw_bytes(const container::ContainerView& c, const std::filesystem::path& session) {
  const std::string where = session.string() + ": ";
  if (is_texel_container(c))
    return make_error(ErrorCode::InvalidArgument, where + "the window counts the samples of image sessions only");
  if (c.metadata.encoder.is_object() && c.metadata.encoder.contains("holdout"))
    return make_error(ErrorCode::InvalidArgument,
                      where + "a held-out encode's ratio counts the kept samples (wtex-eval --holdout prints it)");
  auto sampled = encoder::sample_session(session, encoder::container_sampling(c), 0);
  if (!sampled) return sampled.error();
  const encoder::SampledSession& s = *sampled.value();
  if (s.geometry.atlas.faces != c.atlas.face_count())
    return make_error(ErrorCode::InvalidData, where + "its mesh has " + std::to_string(s.geometry.atlas.faces) +
                                                  " faces, the container " + std::to_string(c.atlas.face_count()) +
                                                  ": not the same object");
  return s.samples().valid_samples() * 3;
}

}  // namespace wtex::runtime::window
