// Checked reads of glTF accessors: every bufferView/buffer offset, stride
// and count is verified before a byte is read. Private to wtex_mesh.
#pragma once

#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/core/result.h"

namespace wtex::gltf_detail {

// A checked view of one accessor's elements.
struct AccessorView {
  const unsigned char* base = nullptr;
  size_t count = 0;
  size_t stride = 0;
  int component_type = 0;
  int components = 0;
  bool normalized = false;
  const unsigned char* element(size_t i) const { return base + i * stride; }
};

// Accessor `index` with `want_components` components per element, all
// elements inside its bufferView and buffer; errors are prefixed by `what`.
Result<AccessorView> checked_accessor(const tinygltf::Model& model, int index,
                                      const std::string& what, int want_components);
// FLOAT VEC3 (positions, normals).
Result<std::vector<glm::vec3>> read_vec3(const tinygltf::Model& model, int index,
                                         const std::string& what);
// FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT VEC2.
Result<std::vector<glm::vec2>> read_texcoords(const tinygltf::Model& model, int index,
                                              const std::string& what);
// UNSIGNED_BYTE/SHORT/INT SCALAR.
Result<std::vector<uint32_t>> read_indices(const tinygltf::Model& model, int index,
                                           const std::string& what);

}  // namespace wtex::gltf_detail
