#include "common/decode/point_light_shading.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "common/brdf/lambert.h"
#include "common/brdf/torrance_sparrow.h"

namespace wtex::decode {

namespace {
// The unit vector towards the light, or zero for a light at the point (it
// then has no direction and every term returns 0).
glm::vec3 direction_to(const glm::vec3& from, const glm::vec3& to) {
  const glm::vec3 d = to - from;
  const float d2 = glm::dot(d, d);
  return d2 > 1e-20f ? d / std::sqrt(d2) : glm::vec3(0.0f);  // d2 > 0: the sqrt and the division are safe
}
}  // namespace

PointReflection reflect_point_lights(const glm::vec3& position, const glm::vec3& n, const glm::vec3& v,
                                     const glm::vec3& kd, const Lobe& lobe, std::span<const ShadingLight> lights) {
  PointReflection out;
  if (!(glm::dot(n, v) > 0.0f)) return out;  // the camera sees the back: no reflection
  for (const ShadingLight& light : lights) {
    const glm::vec3 l = direction_to(position, light.position);
    for (int ch = 0; ch < 3; ++ch) {
      const float li = light.intensity[ch];
      out.diffuse[ch] += li * brdf::lambert(n, l, v, kd[ch]);
      if (lobe.model == container::SpecularModel::SimplifiedTorranceSparrow)
        out.specular[ch] += li * brdf::torrance_sparrow_simple(n, l, v, lobe.ks[ch], lobe.sigma);
      else if (lobe.model == container::SpecularModel::TorranceSparrow)
        out.specular[ch] += li * brdf::torrance_sparrow_full(n, l, v, lobe.ks[ch], lobe.sigma, lobe.fresnel_ior);
    }
  }
  return out;
}

}  // namespace wtex::decode
