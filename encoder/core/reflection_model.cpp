#include "encoder/core/reflection_model.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "common/brdf/angles.h"
#include "common/brdf/fresnel.h"
#include "common/brdf/geometric_attenuation.h"
#include "common/brdf/torrance_sparrow.h"

namespace wtex::encoder {

const char* specular_model_name(SpecularModel model) {
  switch (model) {
    case SpecularModel::None: return "none";
    case SpecularModel::TorranceSparrowSimple: return "torrance-sparrow";
    case SpecularModel::TorranceSparrowFull: return "torrance-sparrow-full";
  }
  return "unknown";
}

Result<SpecularModel> parse_specular_model(const std::string& name) {
  for (SpecularModel m : {SpecularModel::None, SpecularModel::TorranceSparrowSimple, SpecularModel::TorranceSparrowFull})
    if (name == specular_model_name(m)) return m;
  return make_error(ErrorCode::InvalidArgument,
                    "unknown specular model '" + name + "' (expected none, torrance-sparrow, torrance-sparrow-full)");
}

namespace {
// Unit vector from a to b, or zero when the points coincide (a light at the
// surface point has no direction; it then contributes nothing).
glm::vec3 direction_or_zero(const glm::vec3& from, const glm::vec3& to) {
  const glm::vec3 d = to - from;
  const float len2 = glm::dot(d, d);
  if (!(len2 > 1e-20f)) return glm::vec3(0.0f);
  return d / std::sqrt(len2);  // len2 > 0 checked above
}
}  // namespace

void observation_geometry(const glm::vec3& p, const glm::vec3& n, const glm::vec3& c,
                          const std::vector<LightSample>& lights, const std::vector<bool>* shadowed,
                          SpecularModel model, float eta, ObservationGeometry& out) {
  out.diffuse_shading = glm::vec3(0.0f);
  out.specular_terms.clear();
  out.max_cos_incidence = 0;
  const glm::vec3 v = direction_or_zero(p, c);
  const float n_dot_v = glm::dot(n, v);
  out.front_facing = n_dot_v > 0.0f;
  if (!out.front_facing) return;  // the camera sees the back: no reflection observed
  for (size_t l = 0; l < lights.size(); ++l) {
    if (shadowed && (*shadowed)[l]) continue;
    const glm::vec3 L = direction_or_zero(p, lights[l].position);
    const float n_dot_l = glm::dot(n, L);
    if (!(n_dot_l > 0.0f)) continue;  // light behind the surface (or at the point)
    glm::vec3 intensity = lights[l].intensity;
    if (lights[l].inverse_square) {
      const glm::vec3 d = lights[l].position - p;
      // L != 0 above means the light is not at the point, so d² > 1e-20.
      intensity /= glm::dot(d, d);
    }
    out.max_cos_incidence = std::max(out.max_cos_incidence, n_dot_l);
    out.diffuse_shading += intensity * n_dot_l;
    if (model == SpecularModel::None) continue;
    glm::vec3 h;
    if (!brdf::half_vector(L, v, h)) continue;  // L ≈ −V: no half vector, no lobe
    const float alpha = brdf::angle_between(n, h);
    float f = 1.0f;
    if (model == SpecularModel::TorranceSparrowFull) {
      const float v_dot_h = std::max(glm::dot(v, h), 0.0f);
      const float g = brdf::geometric_attenuation(glm::dot(n, h), n_dot_v, n_dot_l, v_dot_h);
      // n_dot_v > 0 was checked above, so the 1/cos θ_r of eq. 9 is finite.
      f = brdf::fresnel_dielectric(v_dot_h, eta) * g / n_dot_v;
    }
    out.specular_terms.push_back({alpha, intensity * f});
  }
}

glm::vec3 evaluate_specular(const SpecularLobe& lobe, const ObservationGeometry& g) {
  glm::vec3 s(0.0f);
  if (lobe.model == SpecularModel::None) return s;
  for (const SpecularTerm& t : g.specular_terms) s += t.weight * brdf::gaussian_lobe(t.alpha, lobe.sigma);
  return lobe.ks * s;
}

glm::vec3 evaluate_reflection(const glm::vec3& kd, const SpecularLobe& lobe, const ObservationGeometry& g) {
  return kd * g.diffuse_shading + evaluate_specular(lobe, g);
}

}  // namespace wtex::encoder
