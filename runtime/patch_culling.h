// Which patches a view can show (Vulkan-free). A face whose outward side
// points away from the camera is hidden on a closed mesh, so its residual
// need not be decoded; the draw culls the same faces (back-face culling with
// every face wound outward), so a skipped patch is never shown either.
//
// "Outward" is the side the face's vertex normals point to: the mesh
// winding is not guaranteed, so faces whose winding disagrees with their
// normals are re-wound on upload (outward_winding).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "common/container/container_reader.h"
#include "runtime/view_setup.h"

namespace wtex::runtime {

class PatchCulling {
 public:
  explicit PatchCulling(const container::ContainerView& c);

  // True when face f must be re-wound (corners 1 and 2 swapped) so that
  // cross(v1 - v0, v2 - v0) points to the side of its vertex normals.
  bool flipped(uint32_t face) const { return flipped_[face] != 0; }
  // Coefficient blocks (indices into the block table) of the faces that can
  // face a camera at `eye` (object space). Conservative: a face is dropped
  // only when it is back-facing by a clear margin, so the rasterizer, which
  // decides with its own rounding, culls at least those faces.
  std::vector<uint32_t> visible_blocks(const std::array<double, 3>& eye) const;
  // The same, less the faces wholly outside the view's frustum (its four
  // side planes through the image borders, and the near plane): a zoomed
  // or panned view decodes only what can reach the image. Conservative
  // too: a face goes only when its bounding sphere lies beyond a plane by
  // a margin. With `frustum` false, visible_blocks(view.camera_position).
  std::vector<uint32_t> visible_blocks(const ViewSetup& view, bool frustum = true) const;

 private:
  bool front_facing(size_t f, const std::array<double, 3>& eye) const;
  std::vector<std::array<float, 4>> bounds_;   // per face: centroid (xyz) and the radius around it (w)
  std::vector<uint8_t> flipped_;
  std::vector<std::array<double, 3>> normal_;  // outward geometric normal (unnormalised)
  std::vector<std::array<double, 3>> corner_;  // vertex 0 of each face
  std::vector<std::vector<uint32_t>> blocks_;  // block indices per face
};

}  // namespace wtex::runtime
