#include "bench/accuracy_time/scene_variants.h"

#include <fstream>

namespace wtex::bench {

std::vector<std::string> effect_variant_names(bool quick) {
  if (quick) return {"scene effects", "no effects"};
  return {"scene effects", "no effects", "shadows only", "noise only", "scene + interreflection"};
}

std::string variant_slug(const std::string& variant) {
  std::string s;
  for (char c : variant) {
    if (std::isalnum(static_cast<unsigned char>(c))) s += c;
    else if (!s.empty() && s.back() != '-') s += '-';
  }
  while (!s.empty() && s.back() == '-') s.pop_back();
  return s;
}

Result<nlohmann::json> read_scene(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return make_error(ErrorCode::NotFound, path.string() + ": cannot open the scene file");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    return make_error(ErrorCode::InvalidData, path.string() + ": not valid JSON: " + e.what());
  }
}

Result<nlohmann::json> make_effect_variant(const nlohmann::json& scene, const std::filesystem::path& scene_path,
                                           const std::string& variant, int interreflection_samples) {
  if (!scene.is_object()) return make_error(ErrorCode::InvalidData, scene_path.string() + ": scene is not a JSON object");
  const std::string rig = scene.contains("rig") && scene["rig"].is_object() ? scene["rig"].value("type", "") : "";
  if (rig == "texel-grid")
    return make_error(ErrorCode::InvalidArgument,
                      scene_path.string() + ": a texel-grid scene has no shadows or interreflection to vary");
  nlohmann::json out = scene;
  // The mesh path is relative to the scene file; the variant lives elsewhere.
  if (out.contains("mesh") && out["mesh"].is_object() && out["mesh"].contains("gltf") && out["mesh"]["gltf"].is_string()) {
    std::filesystem::path g = out["mesh"]["gltf"].get<std::string>();
    if (g.is_relative()) g = std::filesystem::absolute(scene_path).parent_path() / g;
    out["mesh"]["gltf"] = g.lexically_normal().string();
  }
  const nlohmann::json own = scene.value("effects", nlohmann::json::object());
  const nlohmann::json noise = own.contains("noise") && own["noise"] != false ? own["noise"] : nlohmann::json(true);
  nlohmann::json e = nlohmann::json::object();
  if (variant == "scene effects") e = own;
  else if (variant == "no effects") e = nlohmann::json::object();
  else if (variant == "shadows only") e = {{"shadows", true}};
  else if (variant == "noise only") e = {{"noise", noise}};
  else if (variant == "scene + interreflection") {
    e = own;
    e["interreflection"] = {{"samples", interreflection_samples}};
  } else {
    return make_error(ErrorCode::InvalidArgument, "unknown effects variant '" + variant + "'");
  }
  out["effects"] = e;
  if (out.contains("description") && out["description"].is_string())
    out["description"] = out["description"].get<std::string>() + " [wtex-bench variant: " + variant + "]";
  return out;
}

}  // namespace wtex::bench
