// Validating glTF 2.0 reader: tinygltf parses, this file checks every index,
// offset and value before it becomes a project Mesh.
#include "common/mesh/gltf_io.h"

#include <tiny_gltf.h>

#include <bit>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "common/core/atomic_file.h"
#include "common/image/png_io.h"
#include "common/mesh/gltf_accessors.h"
#include "common/mesh/gltf_loader_callbacks.h"
#include "common/mesh/vec_math.h"

namespace wtex {

namespace fs = std::filesystem;

static_assert(std::endian::native == std::endian::little,
              "glTF buffers are little-endian; this reader copies them as is");

using namespace gltf_detail;

namespace {

// Deepest node hierarchy followed; deeper means a cycle or a hostile file.
constexpr int kMaxNodeDepth = 128;

// ---- Node hierarchy --------------------------------------------------------

Result<glm::dmat4> local_transform(const tinygltf::Node& node, const std::string& what) {
  if (node.matrix.size() == 16) {
    glm::dmat4 m;
    for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = node.matrix[static_cast<size_t>(i)];  // column-major, like glTF
    return m;
  }
  if (!node.matrix.empty())
    return make_error(ErrorCode::InvalidData, what + " has a matrix with " +
                                                  std::to_string(node.matrix.size()) +
                                                  " values (need 16)");
  glm::dmat4 t(1.0), r(1.0), s(1.0);
  if (node.translation.size() == 3)
    t = glm::translate(glm::dmat4(1.0), glm::dvec3(node.translation[0], node.translation[1],
                                                   node.translation[2]));
  if (node.rotation.size() == 4) {
    // glTF stores (x, y, z, w); glm::dquat's constructor takes (w, x, y, z).
    glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double len = glm::length(q);
    // A zero or non-finite quaternion has no rotation meaning (and would divide by 0).
    if (!(len > 1e-12) || !std::isfinite(len))
      return make_error(ErrorCode::InvalidData, what + " has a zero or non-finite rotation");
    r = glm::mat4_cast(q / len);
  }
  if (node.scale.size() == 3)
    s = glm::scale(glm::dmat4(1.0), glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return t * r * s;
}

struct Placed {
  int mesh;
  glm::dmat4 transform;
  int node;
};

Status collect_nodes(const tinygltf::Model& model, int node, const glm::dmat4& parent, int depth,
                     std::set<int>& on_path, std::vector<Placed>& out, const std::string& file) {
  const std::string what = file + ": node " + std::to_string(node);
  if (node < 0 || static_cast<size_t>(node) >= model.nodes.size())
    return make_error(ErrorCode::OutOfBounds, what + " does not exist");
  // glTF nodes form disjoint trees: a node reached twice is in a cycle or
  // has two parents. Refusing both (rather than only cycles) also bounds the
  // walk by the node count: a chain of nodes that each list the next one
  // twice would otherwise be followed 2^depth times.
  if (depth > kMaxNodeDepth || on_path.count(node))
    return make_error(ErrorCode::InvalidData,
                      what + " is part of a cycle, has two parents or nests too deeply");
  const tinygltf::Node& n = model.nodes[static_cast<size_t>(node)];
  auto local = local_transform(n, what);
  if (!local) return local.error();
  const glm::dmat4 world = parent * *local;
  for (int i = 0; i < 16; ++i)
    if (!std::isfinite(glm::value_ptr(world)[i]))
      return make_error(ErrorCode::InvalidData, what + " has a non-finite transform");
  if (n.mesh >= 0) {
    if (static_cast<size_t>(n.mesh) >= model.meshes.size())
      return make_error(ErrorCode::OutOfBounds, what + " names mesh " + std::to_string(n.mesh) +
                                                    " which does not exist");
    out.push_back({n.mesh, world, node});
  }
  on_path.insert(node);
  for (int child : n.children)
    WTEX_TRY(collect_nodes(model, child, world, depth + 1, on_path, out, file));
  // `on_path` keeps every node seen (see above), not only the current path.
  return ok_status();
}

Result<std::vector<int>> root_nodes(const tinygltf::Model& model, const std::string& file) {
  if (!model.scenes.empty()) {
    const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (static_cast<size_t>(s) >= model.scenes.size())
      return make_error(ErrorCode::OutOfBounds,
                        file + ": default scene " + std::to_string(s) + " does not exist");
    return model.scenes[static_cast<size_t>(s)].nodes;
  }
  // No scene: every node that is nobody's child is a root.
  std::vector<bool> is_child(model.nodes.size(), false);
  for (const auto& n : model.nodes)
    for (int c : n.children)
      if (c >= 0 && static_cast<size_t>(c) < is_child.size()) is_child[static_cast<size_t>(c)] = true;
  std::vector<int> roots;
  for (size_t i = 0; i < model.nodes.size(); ++i)
    if (!is_child[i]) roots.push_back(static_cast<int>(i));
  return roots;
}

// ---- Primitives ------------------------------------------------------------

struct MergeState {
  Mesh mesh;
  bool texcoords_decided = false;
  bool with_texcoords = false;
  int base_color_image = -1;  // images[] index of the texture chosen, -1 = none
  bool material_decided = false;
};

// The images[] index of a material's base-colour texture, or -1.
Result<int> base_color_image_of(const tinygltf::Model& model, int material, const std::string& what) {
  if (material < 0) return -1;
  if (static_cast<size_t>(material) >= model.materials.size())
    return make_error(ErrorCode::OutOfBounds, what + ": material " + std::to_string(material) +
                                                  " does not exist");
  const auto& tex = model.materials[static_cast<size_t>(material)].pbrMetallicRoughness.baseColorTexture;
  if (tex.index < 0) return -1;
  if (static_cast<size_t>(tex.index) >= model.textures.size())
    return make_error(ErrorCode::OutOfBounds,
                      what + ": texture " + std::to_string(tex.index) + " does not exist");
  if (tex.texCoord != 0)
    return make_error(ErrorCode::Unsupported, what + ": base-colour texture uses TEXCOORD_" +
                                                  std::to_string(tex.texCoord) +
                                                  " (only TEXCOORD_0 is supported)");
  const int source = model.textures[static_cast<size_t>(tex.index)].source;
  if (source < 0 || static_cast<size_t>(source) >= model.images.size())
    return make_error(ErrorCode::OutOfBounds, what + ": texture " + std::to_string(tex.index) +
                                                  " has no valid image source");
  return source;
}

Status add_primitive(const tinygltf::Model& model, const tinygltf::Primitive& prim,
                     const glm::dmat4& transform, const std::string& what, bool want_texture,
                     MergeState& st) {
  if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1)
    return make_error(ErrorCode::Unsupported, what + ": mode " + std::to_string(prim.mode) +
                                                  " (only TRIANGLES = 4 is accepted)");
  auto pos_it = prim.attributes.find("POSITION");
  if (pos_it == prim.attributes.end())
    return make_error(ErrorCode::InvalidData, what + " has no POSITION attribute");
  auto positions = read_vec3(model, pos_it->second, what + " POSITION");
  if (!positions) return positions.error();
  const size_t n = positions->size();
  for (size_t i = 0; i < n; ++i)
    if (!all_finite((*positions)[i]))
      return make_error(ErrorCode::InvalidData, what + ": vertex " + std::to_string(i) +
                                                    " has a NaN or infinite position");

  std::vector<uint32_t> indices;
  if (prim.indices >= 0) {
    auto idx = read_indices(model, prim.indices, what + " indices");
    if (!idx) return idx.error();
    indices = std::move(*idx);
  } else {
    indices.resize(n);
    for (size_t i = 0; i < n; ++i) indices[i] = static_cast<uint32_t>(i);
  }
  if (indices.empty() || indices.size() % 3 != 0)
    return make_error(ErrorCode::InvalidData, what + ": " + std::to_string(indices.size()) +
                                                  " indices do not form whole triangles");
  for (size_t i = 0; i < indices.size(); ++i)
    if (indices[i] >= n)
      return make_error(ErrorCode::OutOfBounds, what + ": index " + std::to_string(i) + " = " +
                                                    std::to_string(indices[i]) +
                                                    " is out of range (" + std::to_string(n) +
                                                    " vertices)");

  std::vector<glm::vec3> normals;
  auto nrm_it = prim.attributes.find("NORMAL");
  if (nrm_it != prim.attributes.end()) {
    auto nr = read_vec3(model, nrm_it->second, what + " NORMAL");
    if (!nr) return nr.error();
    if (nr->size() != n)
      return make_error(ErrorCode::InvalidData, what + ": NORMAL count " +
                                                    std::to_string(nr->size()) +
                                                    " differs from POSITION count " +
                                                    std::to_string(n));
    for (size_t i = 0; i < n; ++i)
      if (!all_finite((*nr)[i]))
        return make_error(ErrorCode::InvalidData, what + ": vertex " + std::to_string(i) +
                                                      " has a NaN or infinite normal");
    normals = std::move(*nr);
  }
  std::vector<glm::vec2> uvs;
  auto uv_it = prim.attributes.find("TEXCOORD_0");
  if (uv_it != prim.attributes.end()) {
    auto uv = read_texcoords(model, uv_it->second, what + " TEXCOORD_0");
    if (!uv) return uv.error();
    if (uv->size() != n)
      return make_error(ErrorCode::InvalidData, what + ": TEXCOORD_0 count differs from POSITION count");
    for (size_t i = 0; i < n; ++i)
      if (!std::isfinite((*uv)[i].x) || !std::isfinite((*uv)[i].y))
        return make_error(ErrorCode::InvalidData, what + ": vertex " + std::to_string(i) +
                                                      " has a NaN or infinite texcoord");
    uvs = std::move(*uv);
  }
  if (!st.texcoords_decided) {
    st.texcoords_decided = true;
    st.with_texcoords = !uvs.empty();
  } else if (st.with_texcoords != !uvs.empty()) {
    return make_error(ErrorCode::Unsupported,
                      what + ": some primitives have TEXCOORD_0 and others do not; merging them "
                             "would invent texcoords");
  }
  if (want_texture) {
    auto image = base_color_image_of(model, prim.material, what);
    if (!image) return image.error();
    if (!st.material_decided) {
      st.material_decided = true;
      st.base_color_image = *image;
      if (prim.material >= 0) {
        const auto& f = model.materials[static_cast<size_t>(prim.material)].pbrMetallicRoughness.baseColorFactor;
        if (f.size() == 4) st.mesh.base_color_factor = glm::vec4(f[0], f[1], f[2], f[3]);
      }
    } else if (*image != st.base_color_image) {
      return make_error(ErrorCode::Unsupported,
                        what + ": primitives use different base-colour textures; one merged mesh "
                               "carries one texture");
    }
  }

  // Transform to object space. Normals use the inverse transpose; a mirror
  // (negative determinant) flips triangle winding to keep fronts outward.
  const glm::dmat3 linear(transform);
  const double det = glm::determinant(linear);
  // A singular transform flattens the mesh: normals would be undefined.
  if (!(std::abs(det) > 1e-300))
    return make_error(ErrorCode::InvalidData, what + ": node transform is singular");
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(linear));
  std::vector<glm::vec3> world_pos(n);
  for (size_t i = 0; i < n; ++i)
    world_pos[i] = glm::vec3(transform * glm::dvec4(glm::dvec3((*positions)[i]), 1.0));
  if (det < 0)
    for (size_t t = 0; t < indices.size(); t += 3) std::swap(indices[t + 1], indices[t + 2]);
  std::vector<glm::vec3> world_nrm;
  if (normals.empty()) {
    world_nrm = compute_area_weighted_normals(world_pos, indices);
  } else {
    world_nrm.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const glm::dvec3 t = normal_matrix * glm::dvec3(normals[i]);
      const double len2 = glm::dot(t, t);
      // A zero normal has no direction; reject rather than invent one.
      if (!(len2 > 1e-30))
        return make_error(ErrorCode::InvalidData,
                          what + ": vertex " + std::to_string(i) + " has a zero-length normal");
      world_nrm[i] = glm::vec3(t / std::sqrt(len2));
    }
  }

  const size_t base = st.mesh.positions.size();
  // Totals, not per primitive: many nodes may place the same mesh.
  if (base + n > kMaxGltfVertices || st.mesh.indices.size() + indices.size() > 3 * kMaxGltfTriangles)
    return make_error(ErrorCode::LimitExceeded, what + ": more than " + std::to_string(kMaxGltfVertices) +
                                                    " vertices or " + std::to_string(kMaxGltfTriangles) +
                                                    " triangles in total");
  st.mesh.positions.insert(st.mesh.positions.end(), world_pos.begin(), world_pos.end());
  st.mesh.normals.insert(st.mesh.normals.end(), world_nrm.begin(), world_nrm.end());
  st.mesh.texcoords.insert(st.mesh.texcoords.end(), uvs.begin(), uvs.end());
  for (uint32_t i : indices) st.mesh.indices.push_back(static_cast<uint32_t>(base) + i);
  return ok_status();
}

bool has_png_signature(const std::vector<unsigned char>& bytes) {
  static const unsigned char kSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return bytes.size() >= 8 && std::memcmp(bytes.data(), kSig, 8) == 0;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

Result<Mesh> load_gltf(const fs::path& path, const GltfLoadOptions& options) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return make_error(ErrorCode::NotFound, file + ": no such file");
  auto bytes = read_file(path, options.max_file_bytes);
  if (!bytes) return bytes.error();
  if (bytes->size() > UINT32_MAX)
    return make_error(ErrorCode::LimitExceeded, file + ": larger than 4 GiB");

  FsGuard guard;
  guard.root = fs::weakly_canonical(fs::absolute(path).parent_path(), ec);
  if (ec) return make_error(ErrorCode::Io, file + ": cannot resolve its folder: " + ec.message());
  guard.max_bytes = options.max_file_bytes;

  tinygltf::Model model;
  ImageCapture capture;
  capture.model = &model;
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(tinygltf::FsCallbacks{&guard_file_exists, &guard_expand_path,
                                              &guard_read_file, &guard_write_file, &guard});
  loader.SetImageLoader(&capture_image, &capture);
  std::string err, warn;
  const std::string base_dir = guard.root.string();
  const auto* data = reinterpret_cast<const unsigned char*>(bytes->data());
  const auto size = static_cast<unsigned int>(bytes->size());
  const bool binary = bytes->size() >= 4 && std::memcmp(bytes->data(), "glTF", 4) == 0;
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, size, base_dir)
                         : loader.LoadASCIIFromString(&model, &err, &warn, bytes->data(), size,
                                                      base_dir);
  if (!guard.violation.empty())
    return make_error(ErrorCode::InvalidData, file + ": " + guard.violation);
  if (!capture.error.empty()) return make_error(ErrorCode::InvalidData, file + ": " + capture.error);
  if (!ok && !guard.missing.empty())
    return make_error(ErrorCode::NotFound, file + ": referenced file '" + guard.missing + "' does not exist");
  if (!ok)
    return make_error(ErrorCode::InvalidData,
                      file + ": not a valid glTF 2.0 file: " + trim(err.empty() ? warn : err));

  for (const std::string& ext : model.extensionsRequired)
    return make_error(ErrorCode::Unsupported,
                      file + ": extensionsRequired lists '" + ext + "', which this reader does not "
                             "implement");

  auto roots = root_nodes(model, file);
  if (!roots) return roots.error();
  std::vector<Placed> placed;
  std::set<int> on_path;
  for (int r : *roots) WTEX_TRY(collect_nodes(model, r, glm::dmat4(1.0), 0, on_path, placed, file));

  MergeState st;
  for (const Placed& p : placed) {
    const tinygltf::Mesh& m = model.meshes[static_cast<size_t>(p.mesh)];
    for (size_t k = 0; k < m.primitives.size(); ++k) {
      const std::string what = file + ": mesh " + std::to_string(p.mesh) + " primitive " +
                               std::to_string(k) + " (node " + std::to_string(p.node) + ")";
      WTEX_TRY(add_primitive(model, m.primitives[k], p.transform, what, options.load_base_color, st));
    }
  }
  if (st.mesh.indices.empty())
    return make_error(ErrorCode::InvalidData, file + ": the scene contains no triangles");

  if (options.load_base_color && st.base_color_image >= 0) {
    const std::string what = file + ": image " + std::to_string(st.base_color_image);
    if (!st.with_texcoords)
      return make_error(ErrorCode::InvalidData, what + " is a base-colour texture but the mesh has "
                                                       "no TEXCOORD_0");
    auto it = capture.encoded.find(st.base_color_image);
    if (it == capture.encoded.end())
      return make_error(ErrorCode::NotFound, what + " has no data");
    const auto& enc = it->second;
    if (!has_png_signature(enc))
      return make_error(ErrorCode::Unsupported, what + " is not a PNG (only PNG textures are decoded)");
    // glTF base-colour textures are sRGB-encoded by definition.
    auto tex = read_png_memory(enc.data(), enc.size(), TransferFunction::Srgb, what);
    if (!tex) return tex.error();
    st.mesh.base_color = std::move(*tex);
  }
  WTEX_TRY(validate_mesh(st.mesh, file));
  return std::move(st.mesh);
}

}  // namespace wtex

