// Sampling the capture images at the atlas texels (encoder step 2): every
// used texel of a face is projected into the image of every grid point,
// tested for visibility, sampled bilinearly from each polarizer image and
// separated into diffuse and specular light.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "common/image/image.h"
#include "common/session/session.h"
#include "encoder/core/capture_grid.h"
#include "encoder/core/depth_map.h"
#include "encoder/core/reflection_model.h"
#include "encoder/core/texel_geometry.h"

namespace wtex::encoder {

// True when something blocks the segment origin + t·dir, t in (0, t_max).
using OcclusionTest = std::function<bool(const glm::vec3& origin, const glm::vec3& dir, float t_max)>;

enum SampleFlags : uint8_t {
  kSampleValid = 1,        // seen (front-facing, unoccluded, inside the image), finite, unsaturated
  kSampleShadowFree = 2,   // no light that is on is blocked (cast-shadow test)
};

struct ShadowMasks;  // shadow_masks.h

struct SamplerSetup {
  const CaptureGrid* grid = nullptr;
  const TexelGeometry* geometry = nullptr;
  const std::vector<ImageF>* images = nullptr;   // indexed like Session::images
  Intrinsics intrinsics;
  std::vector<glm::dmat4> view_poses;            // object → camera, per view
  std::vector<glm::vec3> view_centres;           // camera centre in object coordinates, per view
  std::vector<std::vector<LightSample>> lights;  // per grid point, object coordinates
  OcclusionTest occluded;                        // cast-shadow rays for the fits; empty: none
  // Per view. Visibility is decided by the depth maps: all four pixels of the
  // bilinear footprint must see the texel's own surface, i.e. lie within
  // depth_tolerance_px pixel footprints (scaled by 1/cos θ_r for slanted
  // surfaces) of its depth. Null: no visibility test (a convex object).
  const std::vector<DepthMap>* depth = nullptr;
  float depth_tolerance_px = 2.0f;
  // Samples seen more grazingly than this (cos θ_r = N·V) are dropped: a pixel
  // there covers a long strip of surface and mixes in the silhouette, so no
  // reflection model explains it. They are filled from neighbouring views.
  float min_cos_view = 0.15f;
  float ray_offset = 1e-4f;                      // start rays this far off the surface
  // Per-pixel shadow state per grid point (shadow_masks.h). With it (and depth
  // maps) a sample is shadow-free when all four pixels of its bilinear
  // footprint are lit; without it one shadow ray per texel decides.
  const ShadowMasks* shadow_masks = nullptr;
};

// Builds the per-view and per-grid-point parts of the setup from a session.
Status fill_sampler_views(const Session& session, const CaptureGrid& grid, SamplerSetup& setup);

struct FaceSamples {
  size_t face = 0;
  int m = 0;
  size_t grid = 0;
  // Indexed [texel · grid + g], texel = y·m + x over the whole patch.
  std::vector<uint8_t> flags;
  std::vector<glm::vec3> diffuse;   // I_d
  std::vector<glm::vec3> specular;  // I_s

  size_t at(size_t texel, size_t g) const { return texel * grid + g; }
};

struct SamplerCounters {
  std::atomic<uint64_t> shadow_rays{0};
  std::atomic<uint64_t> valid_samples{0};
  std::atomic<uint64_t> saturated_samples{0};
  std::atomic<uint64_t> depth_edge_samples{0};  // rejected: footprint crosses a depth edge or is hidden
};

// Samples one face. With shadow_test false the cast-shadow rays are not
// traced and every valid sample counts as shadow-free.
void sample_face(const SamplerSetup& setup, size_t face, bool shadow_test, FaceSamples& out,
                 SamplerCounters& counters);

}  // namespace wtex::encoder
