// Embree 3 ray casting against one triangle mesh (move-only RAII owner of the
// device and the committed scene). Thread-safe for concurrent queries.
#pragma once

#include <cstdint>
#include <memory>

#include <glm/glm.hpp>

#include "common/core/result.h"
#include "common/mesh/mesh.h"

namespace wtex::raycast {

struct RayHit {
  bool hit = false;
  uint32_t triangle = 0;
  float b1 = 0, b2 = 0;  // barycentrics of vertices 1 and 2
  float t = 0;
};

class Raycaster {
 public:
  // Builds the BVH. The mesh is copied into Embree-owned buffers.
  static Result<Raycaster> build(const Mesh& mesh);

  Raycaster(Raycaster&&) noexcept;
  Raycaster& operator=(Raycaster&&) noexcept;
  ~Raycaster();

  // Closest hit along origin + t·dir, t in [t_near, t_far].
  RayHit intersect(const glm::vec3& origin, const glm::vec3& dir, float t_near, float t_far) const;
  // True when anything lies along the segment.
  bool occluded(const glm::vec3& origin, const glm::vec3& dir, float t_near, float t_far) const;

 private:
  struct Impl;
  explicit Raycaster(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wtex::raycast
