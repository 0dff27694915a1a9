#include "encoder/core/decoded_model.h"

#include "common/decode/decoded_parameters.h"

namespace wtex::encoder {

namespace {

SpecularModel model_from_container(container::SpecularModel m) {
  switch (m) {
    case container::SpecularModel::None: return SpecularModel::None;
    case container::SpecularModel::SimplifiedTorranceSparrow: return SpecularModel::TorranceSparrowSimple;
    case container::SpecularModel::TorranceSparrow: return SpecularModel::TorranceSparrowFull;
  }
  return SpecularModel::None;
}

}  // namespace

SamplingOptions container_sampling(const container::ContainerView& v, float* min_cos_incidence) {
  SamplingOptions so;
  so.patch_size = static_cast<int>(v.atlas.patch_size);
  if (v.atlas.mixed_sizes())
    for (size_t f = 0; f < v.atlas.face_count(); ++f) so.patch_sides.push_back(v.atlas.side(f));
  so.shadow_test = false;  // only the fits use shadow tests
  const nlohmann::json& sampling = v.metadata.encoder.contains("sampling") ? v.metadata.encoder["sampling"] : nlohmann::json();
  if (!sampling.is_object()) return so;
  so.min_cos_view = sampling.value("min_cos_view", so.min_cos_view);
  so.depth_tolerance_px = sampling.value("depth_tolerance_px", so.depth_tolerance_px);
  if (min_cos_incidence) *min_cos_incidence = sampling.value("min_cos_incidence", *min_cos_incidence);
  return so;
}

Result<FittedModel> decode_model(const container::ContainerView& v, const SampledSession& s, const std::string& what) {
  FittedModel model;
  model.albedo.assign(s.geometry.position.size(), glm::vec3(0.0f));
  model.lobe.model = SpecularModel::None;
  if (v.diffuse) {
    auto a = decode::decode_albedo(*v.diffuse);
    if (!a.ok()) return make_error(a.error().code(), what + ": " + a.error().detail());
    for (size_t f = 0; f < v.atlas.face_count(); ++f) {
      const container::PatchOrigin o = v.atlas.origins[f];
      const int m = s.geometry.atlas.side(f);
      for (int y = 0; y < m; ++y)
        for (int x = 0; x < m; ++x)
          for (uint32_t ch = 0; ch < 3; ++ch)
            model.albedo[s.geometry.index(f, x, y)][ch] =
                a->at(o.x + static_cast<uint32_t>(x), o.y + static_cast<uint32_t>(y), ch);
    }
  }
  if (v.specular) {
    const decode::Lobe l = decode::decode_lobe(*v.specular);
    model.lobe.model = model_from_container(l.model);
    model.lobe.ks = glm::vec3(l.ks[0], l.ks[1], l.ks[2]);
    model.lobe.sigma = l.sigma;
    model.lobe.eta = l.fresnel_ior > 1 ? l.fresnel_ior : 1.5f;
  }
  return model;
}

}  // namespace wtex::encoder
