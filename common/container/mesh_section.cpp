#include "common/container/mesh_section.h"

#include <cmath>

#include "common/container/byte_io.h"
#include "common/container/format.h"
#include "common/container/limits.h"

namespace wtex::container {

namespace {

Error bad(ErrorCode code, const std::string& where, const std::string& what) {
  return make_error(code, where + ": " + what);
}

// The checks shared by the writer (InvalidArgument) and the reader (InvalidData).
Status validate(const MeshData& m, const std::string& where, ErrorCode code) {
  if (m.vertex_count == 0 || m.indices.empty()) return bad(code, where, "mesh has no vertices or no faces");
  if (m.vertex_count > limits::kMaxVertices)
    return bad(ErrorCode::LimitExceeded, where, std::to_string(m.vertex_count) + " vertices, above the limit of " +
                                                    std::to_string(limits::kMaxVertices));
  if (m.indices.size() % 3 != 0) return bad(code, where, "index count is not a multiple of 3");
  if (m.indices.size() / 3 > limits::kMaxFaces)
    return bad(ErrorCode::LimitExceeded, where, std::to_string(m.indices.size() / 3) +
                                                    " faces, above the limit of " + std::to_string(limits::kMaxFaces));
  const uint64_t n3 = uint64_t{m.vertex_count} * 3;
  if (m.positions.size() != n3) return bad(code, where, "positions do not hold 3 floats per vertex");
  if (!m.normals.empty() && m.normals.size() != n3) return bad(code, where, "normals do not hold 3 floats per vertex");
  if (!m.corner_uvs.empty() && m.corner_uvs.size() != uint64_t{m.face_count()} * 6)
    return bad(code, where, "corner UVs do not hold 6 floats per face");
  for (size_t i = 0; i < m.positions.size(); ++i)
    if (!std::isfinite(m.positions[i]))
      return bad(code, where, "position of vertex " + std::to_string(i / 3) + " is not finite");
  for (size_t v = 0; v < m.normals.size() / 3; ++v) {
    const float* n = &m.normals[3 * v];
    if (!std::isfinite(n[0]) || !std::isfinite(n[1]) || !std::isfinite(n[2]))
      return bad(code, where, "normal of vertex " + std::to_string(v) + " is not finite");
    // A zero normal cannot be normalized by the shading code later.
    if (n[0] * n[0] + n[1] * n[1] + n[2] * n[2] < 1e-12f)
      return bad(code, where, "normal of vertex " + std::to_string(v) + " is zero");
  }
  for (size_t i = 0; i < m.corner_uvs.size(); ++i)
    if (!std::isfinite(m.corner_uvs[i]))
      return bad(code, where, "UV of face " + std::to_string(i / 6) + " is not finite");
  for (size_t i = 0; i < m.indices.size(); ++i)
    if (m.indices[i] >= m.vertex_count)
      return bad(ErrorCode::OutOfBounds, where,
                 "face " + std::to_string(i / 3) + " corner " + std::to_string(i % 3) + " uses vertex " +
                     std::to_string(m.indices[i]) + ", not below the vertex count " + std::to_string(m.vertex_count));
  return ok_status();
}

template <typename T>
std::vector<T> copy_array(std::span<const uint8_t> payload, uint64_t offset, uint64_t count) {
  std::vector<T> v(count);
  if (count > 0) std::memcpy(v.data(), payload.data() + offset, count * sizeof(T));
  return v;
}

}  // namespace

Result<std::vector<uint8_t>> serialize_mesh(const MeshData& m) {
  WTEX_TRY(validate(m, "mesh", ErrorCode::InvalidArgument));
  MeshHeader h{};
  h.header_bytes = sizeof(MeshHeader);
  h.vertex_count = m.vertex_count;
  h.face_count = m.face_count();
  h.flags = (m.normals.empty() ? 0u : kMeshHasNormals) | (m.corner_uvs.empty() ? 0u : kMeshHasUvs);
  PayloadBuilder b(sizeof(MeshHeader));
  h.positions_offset = b.append_array(m.positions);
  if (!m.normals.empty()) h.normals_offset = b.append_array(m.normals);
  if (!m.corner_uvs.empty()) h.uvs_offset = b.append_array(m.corner_uvs);
  h.indices_offset = b.append_array(m.indices);
  b.set_header(h);
  return b.take();
}

Result<MeshData> parse_mesh(std::span<const uint8_t> payload, const std::string& where) {
  auto hr = load_payload_header<MeshHeader>(payload, where);
  if (!hr) return hr.error();
  const MeshHeader& h = *hr;
  // Caps first: nothing below allocates more than the payload can back, but
  // the caps keep the per-element loops bounded too.
  if (h.vertex_count > limits::kMaxVertices)
    return bad(ErrorCode::LimitExceeded, where, std::to_string(h.vertex_count) + " vertices, above the limit of " +
                                                    std::to_string(limits::kMaxVertices));
  if (h.face_count > limits::kMaxFaces)
    return bad(ErrorCode::LimitExceeded, where, std::to_string(h.face_count) + " faces, above the limit of " +
                                                    std::to_string(limits::kMaxFaces));
  if ((h.flags & ~(kMeshHasNormals | kMeshHasUvs)) != 0)
    return bad(ErrorCode::Unsupported, where, "unknown mesh flags " + std::to_string(h.flags));
  const uint64_t nv = h.vertex_count;
  const uint64_t nf = h.face_count;
  WTEX_TRY(check_array(payload, h.header_bytes, h.positions_offset, nv * 3, 4, where, "positions"));
  WTEX_TRY(check_array(payload, h.header_bytes, h.indices_offset, nf * 3, 4, where, "indices"));
  if (h.flags & kMeshHasNormals)
    WTEX_TRY(check_array(payload, h.header_bytes, h.normals_offset, nv * 3, 4, where, "normals"));
  if (h.flags & kMeshHasUvs)
    WTEX_TRY(check_array(payload, h.header_bytes, h.uvs_offset, nf * 6, 4, where, "corner UVs"));

  MeshData m;
  m.vertex_count = h.vertex_count;
  m.positions = copy_array<float>(payload, h.positions_offset, nv * 3);
  m.indices = copy_array<uint32_t>(payload, h.indices_offset, nf * 3);
  if (h.flags & kMeshHasNormals) m.normals = copy_array<float>(payload, h.normals_offset, nv * 3);
  if (h.flags & kMeshHasUvs) m.corner_uvs = copy_array<float>(payload, h.uvs_offset, nf * 6);
  WTEX_TRY(validate(m, where, ErrorCode::InvalidData));
  return m;
}

}  // namespace wtex::container
