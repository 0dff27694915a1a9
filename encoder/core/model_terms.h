// The parts of the reflection model that do not depend on the albedo, per
// valid sample: the diffuse shading S and the lobe's specular term. The
// residual is input − (K_d ⊙ S + specular) (eq. 1), and only K_d changes
// between the passes of a budget search (each albedo step the byte split
// tries), so holding these terms lets a pass skip the observation geometry
// and the lobe, the largest cost of building a face's blocks. The residual
// it gives is bit for bit the one computed from the geometry.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "common/core/result.h"
#include "encoder/core/cluster.h"

namespace wtex::encoder {

struct ResidualContext;
class SampleStore;

struct SampleTerms {
  glm::vec3 shading{0.0f};   // S_c: K_d ⊙ S is the diffuse term
  glm::vec3 specular{0.0f};  // the lobe's term
};

// The terms are held only while they stay within this many bytes (24 per
// valid sample: 1 GiB is about 45 M samples), and only for samples held in
// memory: a store on disk was chosen because the samples do not fit.
inline constexpr uint64_t kModelTermsMaxBytes = uint64_t{1} << 30;

class ModelTerms {
 public:
  // The terms of every valid sample of the faces of `share`, in the store's
  // visit order, under ctx's lobe and geometry. Empty (held() false) when the
  // store is not in memory, streams, or its terms exceed kModelTermsMaxBytes.
  static Result<ModelTerms> build(const ResidualContext& ctx, const SampleStore& samples, FaceShare share,
                                  int threads);

  bool held() const { return !faces_.empty(); }
  uint64_t bytes() const { return bytes_; }
  // The terms of a face's samples; empty for a face outside the share.
  const std::vector<SampleTerms>& face(size_t f) const { return faces_[f]; }

 private:
  std::vector<std::vector<SampleTerms>> faces_;
  uint64_t bytes_ = 0;
};

}  // namespace wtex::encoder
