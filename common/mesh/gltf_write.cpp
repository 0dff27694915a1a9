// Self-contained glTF writer: one buffer and one PNG texture, both embedded
// as base64 data URIs, built with nlohmann_json (tinygltf's writer would pull
// in its own image encoder).
#include <bit>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "common/core/atomic_file.h"
#include "common/core/base64.h"
#include "common/image/png_io.h"
#include "common/mesh/gltf_codes.h"
#include "common/mesh/gltf_io.h"

namespace wtex {

namespace {

using namespace gltf_codes;


// Appends raw bytes to the buffer, 4-byte aligned (glTF requires accessor
// offsets to be multiples of the component size), and returns the view.
nlohmann::json append_view(std::string& buffer, const void* data, size_t size, int target) {
  while (buffer.size() % 4 != 0) buffer.push_back('\0');
  nlohmann::json view = {{"buffer", 0}, {"byteOffset", buffer.size()}, {"byteLength", size}};
  if (target != 0) view["target"] = target;
  buffer.append(static_cast<const char*>(data), size);
  return view;
}

}  // namespace

Status write_gltf(const Mesh& mesh, const std::filesystem::path& path) {
  static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian");
  const std::string file = path.string();
  WTEX_TRY(validate_mesh(mesh, file));
  std::string buffer;
  nlohmann::json views = nlohmann::json::array();
  nlohmann::json accessors = nlohmann::json::array();

  const Bounds b = compute_bounds(mesh);
  views.push_back(append_view(buffer, mesh.positions.data(), mesh.positions.size() * 12, kArrayBuffer));
  accessors.push_back({{"bufferView", 0}, {"componentType", kFloat}, {"count", mesh.positions.size()},
                       {"type", "VEC3"}, {"min", {b.min.x, b.min.y, b.min.z}},
                       {"max", {b.max.x, b.max.y, b.max.z}}});
  views.push_back(append_view(buffer, mesh.normals.data(), mesh.normals.size() * 12, kArrayBuffer));
  accessors.push_back({{"bufferView", 1}, {"componentType", kFloat}, {"count", mesh.normals.size()},
                       {"type", "VEC3"}});
  nlohmann::json attributes = {{"POSITION", 0}, {"NORMAL", 1}};
  if (mesh.has_texcoords()) {
    views.push_back(append_view(buffer, mesh.texcoords.data(), mesh.texcoords.size() * 8, kArrayBuffer));
    accessors.push_back({{"bufferView", views.size() - 1}, {"componentType", kFloat},
                         {"count", mesh.texcoords.size()}, {"type", "VEC2"}});
    attributes["TEXCOORD_0"] = accessors.size() - 1;
  }
  views.push_back(append_view(buffer, mesh.indices.data(), mesh.indices.size() * 4, kElementArrayBuffer));
  accessors.push_back({{"bufferView", views.size() - 1}, {"componentType", kUnsignedInt},
                       {"count", mesh.indices.size()}, {"type", "SCALAR"}});
  const size_t index_accessor = accessors.size() - 1;

  const glm::vec4& f = mesh.base_color_factor;
  nlohmann::json pbr = {{"baseColorFactor", {f.r, f.g, f.b, f.a}}, {"metallicFactor", 0.0}};
  nlohmann::json gltf;
  if (mesh.base_color) {
    // 8-bit sRGB is what glTF viewers expect; a texture decoded from 8-bit
    // sRGB (as glTF textures are) re-encodes to the same codes.
    auto png = encode_png(*mesh.base_color, 8, TransferFunction::Srgb, file + ": base-colour texture");
    if (!png) return png.error();
    gltf["images"] = {{{"uri", "data:image/png;base64," + base64_encode(*png)}}};
    gltf["samplers"] = {{{"magFilter", kLinear}, {"minFilter", kLinearMipmapLinear},
                         {"wrapS", kRepeat}, {"wrapT", kRepeat}}};
    gltf["textures"] = {{{"source", 0}, {"sampler", 0}}};
    pbr["baseColorTexture"] = {{"index", 0}};
  }
  gltf["asset"] = {{"version", "2.0"}, {"generator", "wavetex write_gltf"}};
  gltf["scene"] = 0;
  gltf["scenes"] = {{{"nodes", {0}}}};
  gltf["nodes"] = {{{"mesh", 0}}};
  gltf["materials"] = {{{"pbrMetallicRoughness", pbr}}};
  gltf["meshes"] = {{{"primitives", {{{"attributes", attributes},
                                      {"indices", index_accessor},
                                      {"material", 0},
                                      {"mode", 4}}}}}};
  gltf["accessors"] = accessors;
  gltf["bufferViews"] = views;
  gltf["buffers"] = {{{"byteLength", buffer.size()},
                      {"uri", "data:application/octet-stream;base64," + base64_encode(buffer)}}};
  return write_file_atomic(path, gltf.dump() + "\n");
}

}  // namespace wtex
