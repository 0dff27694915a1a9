#include "common/mesh/gltf_accessors.h"

#include <cstring>

namespace wtex::gltf_detail {

namespace {

size_t component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

// Reads component c of element i as float (floats as is, normalized
// unsigned integers scaled to [0, 1]); caller checked the type.
float read_component(const AccessorView& v, size_t i, int c) {
  const unsigned char* p = v.element(i);
  switch (v.component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p + 4 * static_cast<size_t>(c), 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[c] / 255.0f;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t u;
      std::memcpy(&u, p + 2 * static_cast<size_t>(c), 2);
      return u / 65535.0f;
    }
    default: return 0.0f;
  }
}

}  // namespace

Result<AccessorView> checked_accessor(const tinygltf::Model& model, int index,
                                      const std::string& what, int want_components) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size())
    return make_error(ErrorCode::OutOfBounds,
                      what + ": accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& acc = model.accessors[static_cast<size_t>(index)];
  const std::string where = what + ": accessor " + std::to_string(index);
  if (acc.sparse.isSparse)
    return make_error(ErrorCode::Unsupported, where + " is sparse (not supported)");
  if (acc.bufferView < 0 || static_cast<size_t>(acc.bufferView) >= model.bufferViews.size())
    return make_error(ErrorCode::OutOfBounds, where + " has no valid bufferView");
  const int comps = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(acc.type));
  if (comps != want_components)
    return make_error(ErrorCode::InvalidData, where + " has " + std::to_string(comps) +
                                                  " components, expected " +
                                                  std::to_string(want_components));
  const size_t csize = component_size(acc.componentType);
  if (csize == 0)
    return make_error(ErrorCode::InvalidData, where + " has an unknown component type " +
                                                  std::to_string(acc.componentType));
  if (acc.count == 0) return make_error(ErrorCode::InvalidData, where + " is empty");
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(acc.bufferView)];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size())
    return make_error(ErrorCode::OutOfBounds, where + ": bufferView " +
                                                  std::to_string(acc.bufferView) +
                                                  " names no buffer");
  const std::vector<unsigned char>& data = model.buffers[static_cast<size_t>(view.buffer)].data;
  // Every comparison is arranged as "a <= limit - b" after checking b <= limit,
  // so no sum can wrap around.
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
    return make_error(ErrorCode::OutOfBounds, where + ": bufferView " +
                                                  std::to_string(acc.bufferView) +
                                                  " lies outside its buffer");
  const size_t elem = csize * static_cast<size_t>(comps);
  const size_t stride = view.byteStride ? view.byteStride : elem;
  if (stride < elem)
    return make_error(ErrorCode::InvalidData, where + ": byteStride " + std::to_string(stride) +
                                                  " is smaller than an element");
  const size_t last = acc.count - 1;
  if (acc.byteOffset > view.byteLength || elem > view.byteLength - acc.byteOffset ||
      last > (view.byteLength - acc.byteOffset - elem) / stride)  // stride >= elem > 0
    return make_error(ErrorCode::OutOfBounds, where + ": " + std::to_string(acc.count) +
                                                  " elements overrun bufferView " +
                                                  std::to_string(acc.bufferView));
  AccessorView out;
  out.base = data.data() + view.byteOffset + acc.byteOffset;
  out.count = acc.count;
  out.stride = stride;
  out.component_type = acc.componentType;
  out.components = comps;
  out.normalized = acc.normalized;
  return out;
}

Result<std::vector<glm::vec3>> read_vec3(const tinygltf::Model& model, int index,
                                         const std::string& what) {
  auto v = checked_accessor(model, index, what, 3);
  if (!v) return v.error();
  if (v->component_type != TINYGLTF_COMPONENT_TYPE_FLOAT)
    return make_error(ErrorCode::Unsupported, what + ": accessor " + std::to_string(index) +
                                                  " is not FLOAT");
  std::vector<glm::vec3> out(v->count);
  for (size_t i = 0; i < v->count; ++i)
    out[i] = glm::vec3(read_component(*v, i, 0), read_component(*v, i, 1),
                       read_component(*v, i, 2));
  return out;
}

Result<std::vector<glm::vec2>> read_texcoords(const tinygltf::Model& model, int index,
                                              const std::string& what) {
  auto v = checked_accessor(model, index, what, 2);
  if (!v) return v.error();
  const bool ok = v->component_type == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                  (v->normalized && (v->component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                     v->component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
  if (!ok)
    return make_error(ErrorCode::InvalidData,
                      what + ": accessor " + std::to_string(index) +
                          " must be FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT");
  std::vector<glm::vec2> out(v->count);
  for (size_t i = 0; i < v->count; ++i)
    out[i] = glm::vec2(read_component(*v, i, 0), read_component(*v, i, 1));
  return out;
}

Result<std::vector<uint32_t>> read_indices(const tinygltf::Model& model, int index,
                                           const std::string& what) {
  auto v = checked_accessor(model, index, what, 1);
  if (!v) return v.error();
  std::vector<uint32_t> out(v->count);
  for (size_t i = 0; i < v->count; ++i) {
    const unsigned char* p = v->element(i);
    switch (v->component_type) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[i] = p[0]; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t u;
        std::memcpy(&u, p, 2);
        out[i] = u;
        break;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: std::memcpy(&out[i], p, 4); break;
      default:
        return make_error(ErrorCode::InvalidData, what + ": index accessor " +
                                                      std::to_string(index) +
                                                      " is not an unsigned integer type");
    }
  }
  return out;
}

}  // namespace wtex::gltf_detail
