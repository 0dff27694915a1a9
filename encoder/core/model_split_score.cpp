#include "encoder/core/model_split_score.h"

#include <array>
#include <vector>

#include "common/core/parallel.h"
#include "common/wavelet/sparse_selection.h"

namespace wtex::encoder {

namespace {

// Squared errors of one face: model, diffuse, specular.
using FaceErrors = std::array<double, 3>;

double squared(const glm::vec3& d) {
  return static_cast<double>(d.x) * d.x + static_cast<double>(d.y) * d.y + static_cast<double>(d.z) * d.z;
}

Status face_errors(const SampledSession& s, const ResidualContext& ctx, size_t face, FaceErrors& out) {
  ObservationGeometry g;
  return s.samples().visit(face, [&](const CachedSample& cs) {
    const ModelParts m = model_parts_at(ctx, face, cs, g);
    out[0] += squared(m.diffuse + m.specular - cs.total());
    out[1] += squared(m.diffuse - cs.diffuse);
    out[2] += squared(m.specular - cs.specular);
  });
}

}  // namespace

Result<ModelSplit> score_model_split(const SampledSession& s, const ResidualContext& ctx, int threads) {
  const size_t faces = s.samples().face_count();
  std::vector<FaceErrors> per_face(faces, FaceErrors{0, 0, 0});
  WTEX_TRY(wtex::parallel_for_status(
      faces,
      [&](size_t b, size_t e) -> Status {
        for (size_t f = b; f < e; ++f) WTEX_TRY(face_errors(s, ctx, f, per_face[f]));
        return ok_status();
      },
      threads));
  // Summed in face order: the figure does not depend on the thread count.
  FaceErrors total{0, 0, 0};
  for (const FaceErrors& f : per_face)
    for (int i = 0; i < 3; ++i) total[i] += f[i];
  ModelSplit r;
  r.values = s.samples().valid_samples() * 3;
  r.model_psnr_db = wavelet::psnr_db(total[0], 1.0, r.values);
  r.diffuse_psnr_db = wavelet::psnr_db(total[1], 1.0, r.values);
  r.specular_psnr_db = wavelet::psnr_db(total[2], 1.0, r.values);
  return r;
}

}  // namespace wtex::encoder
