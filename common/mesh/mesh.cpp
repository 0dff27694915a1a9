#include "common/mesh/mesh.h"

#include <cmath>

#include "common/mesh/vec_math.h"

namespace wtex {

Bounds compute_bounds(const Mesh& mesh) {
  Bounds b;
  if (mesh.positions.empty()) return b;
  b.min = b.max = mesh.positions.front();
  for (const glm::vec3& p : mesh.positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

std::vector<glm::vec3> compute_area_weighted_normals(const std::vector<glm::vec3>& positions,
                                                     const std::vector<uint32_t>& indices,
                                                     size_t* degenerate_vertices) {
  // Accumulate in double: a vertex shared by many thin triangles sums many
  // small cross products of mixed sign.
  std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0.0));
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const uint32_t i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
    if (i0 >= positions.size() || i1 >= positions.size() || i2 >= positions.size()) continue;
    const glm::dvec3 p0(positions[i0]), p1(positions[i1]), p2(positions[i2]);
    // The cross product's length is twice the triangle area: that is the weight.
    const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
    sum[i0] += n;
    sum[i1] += n;
    sum[i2] += n;
  }
  std::vector<glm::vec3> normals(positions.size());
  size_t degenerate = 0;
  const glm::dvec3 fallback(0.0, 0.0, 1.0);
  for (size_t i = 0; i < sum.size(); ++i) {
    const double len2 = glm::dot(sum[i], sum[i]);
    // Same floor as safe_normalize: below it the direction is meaningless.
    if (!(len2 > 1e-200) || !std::isfinite(len2)) ++degenerate;
    normals[i] = glm::vec3(safe_normalize(sum[i], fallback));
  }
  if (degenerate_vertices) *degenerate_vertices = degenerate;
  return normals;
}

Status validate_mesh(const Mesh& mesh, const std::string& what) {
  if (mesh.positions.empty() || mesh.indices.empty())
    return make_error(ErrorCode::InvalidData, what + ": mesh has no triangles");
  if (mesh.indices.size() % 3 != 0)
    return make_error(ErrorCode::InvalidData, what + ": index count " +
                                                  std::to_string(mesh.indices.size()) +
                                                  " is not a multiple of 3");
  if (mesh.normals.size() != mesh.positions.size())
    return make_error(ErrorCode::InvalidData,
                      what + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                          std::to_string(mesh.positions.size()) + " positions");
  if (!mesh.texcoords.empty() && mesh.texcoords.size() != mesh.positions.size())
    return make_error(ErrorCode::InvalidData,
                      what + ": " + std::to_string(mesh.texcoords.size()) + " texcoords for " +
                          std::to_string(mesh.positions.size()) + " positions");
  for (size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= mesh.positions.size())
      return make_error(ErrorCode::OutOfBounds,
                        what + ": index " + std::to_string(i) + " = " +
                            std::to_string(mesh.indices[i]) + " is out of range (" +
                            std::to_string(mesh.positions.size()) + " vertices)");
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!all_finite(mesh.positions[i]))
      return make_error(ErrorCode::InvalidData,
                        what + ": vertex " + std::to_string(i) + " has a NaN or infinite position");
    if (!all_finite(mesh.normals[i]))
      return make_error(ErrorCode::InvalidData,
                        what + ": vertex " + std::to_string(i) + " has a NaN or infinite normal");
  }
  for (size_t i = 0; i < mesh.texcoords.size(); ++i)
    if (!std::isfinite(mesh.texcoords[i].x) || !std::isfinite(mesh.texcoords[i].y))
      return make_error(ErrorCode::InvalidData,
                        what + ": vertex " + std::to_string(i) + " has a NaN or infinite texcoord");
  for (int c = 0; c < 4; ++c)
    if (!std::isfinite(mesh.base_color_factor[c]))
      return make_error(ErrorCode::InvalidData, what + ": base colour factor is not finite");
  if (mesh.base_color) {
    if (mesh.texcoords.empty())
      return make_error(ErrorCode::InvalidData,
                        what + ": base-colour texture without texcoords");
    WTEX_TRY(check_image_shape(mesh.base_color->width, mesh.base_color->height,
                               mesh.base_color->channels, what + ": base-colour texture"));
    WTEX_TRY(check_image_finite(*mesh.base_color, what + ": base-colour texture"));
  }
  return ok_status();
}

}  // namespace wtex
