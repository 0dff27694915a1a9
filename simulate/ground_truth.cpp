#include "simulate/ground_truth.h"

#include <string>
#include <vector>

#include "simulate/surface.h"

namespace wtex::sim {
namespace {

std::vector<std::string> effect_names(const EffectsSpec& e) {
  std::vector<std::string> n;
  if (e.shadows) n.push_back("shadows");
  if (e.interreflection) n.push_back("interreflection");
  if (e.extinction_ratio) n.push_back("polarizer_leakage");
  if (e.noise) n.push_back("noise");
  if (e.exposure) n.push_back("exposure");
  if (e.pose_jitter) n.push_back("pose_jitter");
  if (e.camera_response) n.push_back("camera_response");
  if (e.supersampling) n.push_back("supersampling");
  return n;
}

// Bakes texture-space values into a size×size map at texel centres.
template <typename F>
ImageF bake_map(int size, int channels, F value) {
  ImageF img(size, size, channels);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const glm::vec2 uv((x + 0.5f) / static_cast<float>(size), (y + 0.5f) / static_cast<float>(size));
      const glm::vec3 v = value(uv);
      for (int c = 0; c < channels; ++c) img.at(x, y, c) = v[c];
    }
  return img;
}

// Bakes a one-channel scale map (roughness, ks) at w×h texel centres.
template <typename F>
ImageF bake_scale(int w, int h, F value) {
  ImageF img(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at(x, y, 0) = value(glm::vec2((x + 0.5f) / w, (y + 0.5f) / h));
  return img;
}

nlohmann::json scale_map_json(const ScaleMapSpec& map, const char* file, const char* meaning) {
  return {{"pattern", pattern_name(map.pattern)}, {"min", map.min},   {"max", map.max},
          {"scale", map.scale},                   {"file", file},     {"meaning", meaning}};
}

}  // namespace

nlohmann::json pose_json(const glm::dmat4& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return rows;
}

SpecularTruth specular_truth(const Scene& scene) {
  const SpecularSpec& s = scene.material.specular;
  SpecularTruth t;
  t.model = specular_model_name(s.model);
  t.ks = s.ks;
  t.sigma = s.model == SpecularModel::Ward ? 0.0 : s.sigma;
  nlohmann::json p = nlohmann::json::object();
  p["diffuse_model"] = diffuse_model_name(scene.material.diffuse);
  if (scene.material.diffuse == DiffuseModel::OrenNayar) p["diffuse_sigma"] = scene.material.diffuse_sigma;
  if (s.model == SpecularModel::TorranceSparrowFull) p["eta"] = s.eta;
  if (s.model == SpecularModel::Ward) {
    p["alpha_x"] = s.alpha_x;
    p["alpha_y"] = s.alpha_y;
  }
  if (s.roughness_map)
    p["roughness_map"] = scale_map_json(*s.roughness_map, kRoughnessTruthFile,
                                        "multiplies sigma (Torrance-Sparrow) or alpha_x and alpha_y (Ward)");
  if (s.ks_map) p["ks_map"] = scale_map_json(*s.ks_map, kKsScaleTruthFile, "multiplies ks");
  p["reflectance_convention"] =
      "pixel = light intensity x (albedo x diffuse term + ks x specular term); K_d, K_s include the light";
  t.parameters = p;
  return t;
}

Status write_ground_truth_maps(const Scene& scene, const Mesh* mesh, SessionWriter& writer, GroundTruth& truth,
                               int texel_w, int texel_h) {
  const MaterialSpec& m = scene.material;
  ImageF albedo;
  if (m.albedo.from_texture) {
    // The true albedo is the texture itself (× factor), at its own resolution.
    const ImageF& tex = *mesh->base_color;
    albedo = ImageF(tex.width, tex.height, 3);
    const glm::vec4 f = mesh->base_color_factor;
    for (int y = 0; y < tex.height; ++y)
      for (int x = 0; x < tex.width; ++x)
        for (int c = 0; c < 3; ++c) albedo.at(x, y, c) = f[c] * tex.at(x, y, tex.channels >= 3 ? c : 0);
  } else if (texel_w > 0) {
    albedo = ImageF(texel_w, texel_h, 3);
    for (int y = 0; y < texel_h; ++y)
      for (int x = 0; x < texel_w; ++x) {
        const glm::vec3 a = albedo_at(m, Mesh{}, glm::vec2((x + 0.5f) / texel_w, (y + 0.5f) / texel_h));
        for (int c = 0; c < 3; ++c) albedo.at(x, y, c) = a[c];
      }
  } else {
    albedo = bake_map(scene.output.albedo_map_size, 3, [&](glm::vec2 uv) { return albedo_at(m, Mesh{}, uv); });
  }
  WTEX_TRY(writer.write_image_file(kAlbedoTruthFile, albedo));
  truth.albedo_file = kAlbedoTruthFile;
  const int size = texel_w > 0 ? texel_w : scene.output.albedo_map_size;
  const int size_y = texel_w > 0 ? texel_h : size;
  if (m.specular.roughness_map)
    WTEX_TRY(writer.write_image_file(kRoughnessTruthFile, bake_scale(size, size_y, [&](glm::vec2 uv) {
      return roughness_scale_at(m, uv);
    })));
  if (m.specular.ks_map)
    WTEX_TRY(writer.write_image_file(kKsScaleTruthFile, bake_scale(size, size_y, [&](glm::vec2 uv) {
      return ks_scale_at(m, uv);
    })));
  truth.specular = specular_truth(scene);
  return ok_status();
}
nlohmann::json base_calibration(const Scene& scene, uint64_t seed) {
  nlohmann::json c;
  c["source"] = "wtex-simulate";
  c["scene"] = scene.file.filename().string();
  c["description"] = scene.description;
  c["seed"] = seed;
  c["effects"] = effect_names(scene.effects);
  c["polarizer_reference"] = "polarizer_deg is relative to the light's polarizer: 0 = parallel (I_max), 90 = crossed (I_min)";
  if (scene.effects.extinction_ratio) c["extinction_ratio"] = *scene.effects.extinction_ratio;
  if (scene.effects.supersampling) c["supersampling"] = {{"per_axis", scene.effects.supersampling->per_axis}};
  if (scene.effects.noise) c["noise"] = {{"gain", scene.effects.noise->gain}, {"read_sigma", scene.effects.noise->read_sigma}};
  return c;
}

}  // namespace wtex::sim
