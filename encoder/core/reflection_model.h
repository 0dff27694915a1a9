// The parametric reflection model of the encoder (paper eq. 1's I_reflect):
// per-texel Lambert K_d (eq. 8) plus one global Torrance–Sparrow lobe
// (eq. 13, or eq. 9 with Fresnel and geometric attenuation), summed over the
// point lights that are on (eq. 2 without the 1/L normalisation: K_d and K_s
// are in the units of one light of intensity 1, see common/brdf/conventions.h).
//
// The geometry of one observation is split from the parameters so that the
// fits can reuse it: the diffuse shading S_c = Σ_l I_l,c max(N·L_l, 0) and the
// specular terms (α_l, I_l,c · f_l) do not depend on K_d, K_s or σ.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "common/core/result.h"
#include "encoder/core/specular_fit.h"

namespace wtex::encoder {

enum class SpecularModel {
  None,
  TorranceSparrowSimple,  // eq. 13
  TorranceSparrowFull,    // eq. 9
};
const char* specular_model_name(SpecularModel model);  // "none", "torrance-sparrow", "torrance-sparrow-full"
Result<SpecularModel> parse_specular_model(const std::string& name);

struct LightSample {
  glm::vec3 position{0.0f};   // object coordinates for this view
  glm::vec3 intensity{1.0f};  // per channel
  bool inverse_square = false;  // strength / d² (session falloff "inverse-square")
};

struct ObservationGeometry {
  glm::vec3 diffuse_shading{0.0f};  // S_c
  std::vector<SpecularTerm> specular_terms;  // one per light that reaches the point
  float max_cos_incidence = 0;      // best N·L over the lights
  bool front_facing = false;        // N·V > 0
};

// Fills `out` for a surface point p with unit normal n seen from camera
// centre c (all object coordinates). eta is the relative refractive index
// used by eq. 9's Fresnel term. Lights listed in `shadowed` are skipped (the
// caller's cast-shadow test). Back-facing points (N·V <= 0) get no light.
void observation_geometry(const glm::vec3& p, const glm::vec3& n, const glm::vec3& c,
                          const std::vector<LightSample>& lights, const std::vector<bool>* shadowed,
                          SpecularModel model, float eta, ObservationGeometry& out);

struct SpecularLobe {
  SpecularModel model = SpecularModel::TorranceSparrowSimple;
  glm::vec3 ks{0.0f};
  float sigma = 0.1f;
  float eta = 1.5f;
};

// I_reflect for one observation: K_d ⊙ S + K_s ⊙ Σ_l w_l exp(−α_l²/2σ²).
glm::vec3 evaluate_reflection(const glm::vec3& kd, const SpecularLobe& lobe, const ObservationGeometry& g);
// The specular part alone.
glm::vec3 evaluate_specular(const SpecularLobe& lobe, const ObservationGeometry& g);

}  // namespace wtex::encoder
