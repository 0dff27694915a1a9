// glTF 2.0 JSON for an ExportModel, with nlohmann_json: one node, one mesh
// primitive, one material (metallic-roughness + KHR_materials_specular), the
// base colour as an embedded PNG (docs/export.md).
#include "export/gltf_document.h"

#include <bit>

#include <glm/common.hpp>

#include "common/image/png_io.h"
#include "common/mesh/gltf_codes.h"

namespace wtex::exporter {

namespace {

using namespace wtex::gltf_codes;


// Appends bytes 4-byte aligned (accessor offsets must be multiples of the
// component size) and returns the buffer view's index.
size_t append_view(GltfDocument& d, const void* data, size_t size, int target) {
  while (d.buffer.size() % 4 != 0) d.buffer.push_back('\0');
  nlohmann::json view = {{"buffer", 0}, {"byteOffset", d.buffer.size()}, {"byteLength", size}};
  if (target != 0) view["target"] = target;
  d.buffer.append(static_cast<const char*>(data), size);
  d.json["bufferViews"].push_back(view);
  return d.json["bufferViews"].size() - 1;
}

size_t add_accessor(GltfDocument& d, nlohmann::json accessor) {
  d.json["accessors"].push_back(std::move(accessor));
  return d.json["accessors"].size() - 1;
}

// POSITION needs min and max (glTF 2.0, 3.6.2.4).
nlohmann::json position_accessor(size_t view, const std::vector<glm::vec3>& p) {
  glm::vec3 lo = p.front(), hi = p.front();
  for (const glm::vec3& q : p) {
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  return {{"bufferView", view}, {"componentType", kFloat}, {"count", p.size()}, {"type", "VEC3"},
          {"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}};
}

nlohmann::json add_mesh(GltfDocument& d, const ExportMesh& m) {
  const size_t pv = append_view(d, m.positions.data(), m.positions.size() * sizeof(glm::vec3), kArrayBuffer);
  const size_t pos = add_accessor(d, position_accessor(pv, m.positions));
  const size_t nv = append_view(d, m.normals.data(), m.normals.size() * sizeof(glm::vec3), kArrayBuffer);
  const size_t nrm = add_accessor(d, {{"bufferView", nv}, {"componentType", kFloat}, {"count", m.normals.size()},
                                      {"type", "VEC3"}});
  const size_t tv = append_view(d, m.uvs.data(), m.uvs.size() * sizeof(glm::vec2), kArrayBuffer);
  const size_t uv = add_accessor(d, {{"bufferView", tv}, {"componentType", kFloat}, {"count", m.uvs.size()},
                                     {"type", "VEC2"}});
  const size_t iv = append_view(d, m.indices.data(), m.indices.size() * 4, kElementArrayBuffer);
  const size_t idx = add_accessor(d, {{"bufferView", iv}, {"componentType", kUnsignedInt},
                                      {"count", m.indices.size()}, {"type", "SCALAR"}});
  return {{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}},
          {"indices", idx}, {"material", 0}, {"mode", kTriangles}};
}

nlohmann::json material(const PbrSpecular& s) {
  nlohmann::json pbr = {{"baseColorTexture", {{"index", 0}}}, {"metallicFactor", 0.0},
                        {"roughnessFactor", s.roughness}};
  const auto& c = s.specular_color;
  nlohmann::json specular = {{"specularFactor", s.specular_factor}};
  if (s.present) specular["specularColorFactor"] = {c[0], c[1], c[2]};
  return {{"name", "wavetex fit"}, {"pbrMetallicRoughness", pbr},
          {"extensions", {{"KHR_materials_specular", specular}}}};
}

}  // namespace

Result<GltfDocument> make_gltf_document(const ExportModel& model, const std::string& generator,
                                        const std::string& what) {
  static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian");
  GltfDocument d;
  d.json = {{"asset", {{"version", "2.0"}, {"generator", generator}}},
            {"extensionsUsed", nlohmann::json::array({"KHR_materials_specular"})},
            {"scene", 0},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}, {"name", "wavetex object"}}}},
            {"bufferViews", nlohmann::json::array()},
            {"accessors", nlohmann::json::array()}};
  const nlohmann::json primitive = add_mesh(d, model.mesh);
  d.json["meshes"] = {{{"primitives", {primitive}}}};
  // 8-bit sRGB: what glTF requires of a base-colour texture.
  auto png = encode_png(model.base_color, 8, TransferFunction::Srgb, what + ": base-colour texture");
  if (!png) return png.error();
  const size_t image_view = append_view(d, png->data(), png->size(), 0);
  d.json["images"] = {{{"bufferView", image_view}, {"mimeType", "image/png"}}};
  // No mipmaps and clamped: a minified lookup must not blend neighbouring patches.
  d.json["samplers"] = {{{"magFilter", kLinear}, {"minFilter", kLinear}, {"wrapS", kClampToEdge},
                         {"wrapT", kClampToEdge}}};
  d.json["textures"] = {{{"source", 0}, {"sampler", 0}}};
  // An explicit array: a braced single json value is copied, not wrapped, by
  // some compilers (clang), and glTF needs "materials" to be an array.
  d.json["materials"] = nlohmann::json::array({material(model.specular)});
  while (d.buffer.size() % 4 != 0) d.buffer.push_back('\0');
  d.json["buffers"] = {{{"byteLength", d.buffer.size()}}};
  return d;
}

}  // namespace wtex::exporter
