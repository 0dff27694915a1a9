#include "simulate/shading.h"

#include "common/brdf/lambert.h"
#include "common/brdf/oren_nayar.h"
#include "common/brdf/torrance_sparrow.h"
#include "common/brdf/ward.h"

namespace wtex::sim {

float diffuse_term(const MaterialSpec& material, const glm::vec3& n, const glm::vec3& l, const glm::vec3& v) {
  if (material.diffuse == DiffuseModel::Lambert) return brdf::lambert(n, l, v, 1.0f);
  return brdf::oren_nayar(n, l, v, 1.0f, static_cast<float>(material.diffuse_sigma));
}

namespace {

// The lobe with K_s = 1 and the point's roughness.
float lobe_term(const MaterialSpec& material, const SurfacePoint& p, const glm::vec3& l, const glm::vec3& v) {
  const SpecularSpec& s = material.specular;
  const float k = p.roughness_scale;
  switch (s.model) {
    case SpecularModel::None: return 0.0f;
    case SpecularModel::TorranceSparrow:
      return brdf::torrance_sparrow_simple(p.normal, l, v, 1.0f, k * static_cast<float>(s.sigma));
    case SpecularModel::TorranceSparrowFull:
      return brdf::torrance_sparrow_full(p.normal, l, v, 1.0f, k * static_cast<float>(s.sigma),
                                         static_cast<float>(s.eta));
    case SpecularModel::Ward:
      return brdf::ward_anisotropic(p.normal, p.tangent, p.bitangent, l, v, 1.0f, k * static_cast<float>(s.alpha_x),
                                    k * static_cast<float>(s.alpha_y));
  }
  return 0.0f;
}

}  // namespace

float specular_term(const MaterialSpec& material, const SurfacePoint& p, const glm::vec3& l, const glm::vec3& v) {
  return p.ks_scale * lobe_term(material, p, l, v);
}

}  // namespace wtex::sim
