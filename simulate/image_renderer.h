// Ray-cast rendering of one shot (a view and its lights) into separate
// diffuse and specular radiance buffers. Each pass runs only when the scene
// asks for it: shadow rays only with effects.shadows, bounce rays only with
// effects.interreflection, specular evaluations only when the specular model
// is not "none". The passes are timed separately (stats.stage_seconds).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "common/mesh/mesh.h"
#include "common/raycast/raycaster.h"
#include "simulate/scene.h"
#include "simulate/stats.h"
#include "simulate/surface.h"

namespace wtex::sim {

// Primary-ray result for one view, reused by every shot of that view.
struct ViewGeometry {
  glm::vec3 camera_position{0.0f};  // object coordinates
  glm::dmat4 camera_to_object{1.0};
  // The ray grid: the image size times the supersampling factor per axis
  // (one ray per pixel centre without effects.supersampling).
  int width = 0, height = 0;
  std::vector<uint8_t> hit;          // per ray: 1 if the ray hit the mesh
  std::vector<SurfacePoint> points;  // per ray (meaningful where hit)
};

// A light as the shading sees it, in object coordinates.
struct ShadingLight {
  glm::vec3 position{0.0f};
  glm::vec3 intensity{1.0f};
  bool inverse_square = false;
};

// Linear radiance per pixel, light intensity included (conventions.h).
struct ShotRadiance {
  std::vector<glm::vec3> diffuse;   // unpolarised part (Lambert/Oren–Nayar + bounce)
  std::vector<glm::vec3> specular;  // keeps the light's polarisation
};

// Stage "effect.supersampling": box-filters a supersampled shot (k·w × k·h
// rays) into w × h pixels, each pixel the mean of its k² rays (misses count
// as 0, so a silhouette pixel gets the covered fraction of the surface's
// light, as a sensor would). k = 1 leaves it unchanged.
void box_filter_radiance(ShotRadiance& radiance, int width, int height, int k);

class ImageRenderer {
 public:
  // ray_epsilon: offset along the geometric normal for secondary rays (object
  // units, scaled to the mesh size by the caller).
  ImageRenderer(const Scene& scene, const Mesh& mesh, const raycast::Raycaster& raycaster, const SurfaceTables& tables,
                SimulateStats& stats, int threads, uint64_t seed, float ray_epsilon);

  // Stage "primary": one ray through each pixel centre, or per_axis² rays on
  // a regular grid inside each pixel with effects.supersampling.
  void trace_primary(const glm::dmat4& object_to_camera, ViewGeometry& out) const;

  // Stages "shadows", "interreflection", "shading". shot_key makes the bounce
  // directions of different shots independent (and reproducible).
  // out has one value per ray of view (view.width × view.height).
  void render_shot(const ViewGeometry& view, const std::vector<ShadingLight>& lights, uint64_t shot_key,
                   ShotRadiance& out) const;

 private:
  glm::vec3 light_irradiance(const ShadingLight& light, const glm::vec3& p, glm::vec3& l_dir, float& dist) const;
  glm::vec3 bounce_radiance(const SurfacePoint& s, const std::vector<ShadingLight>& lights, uint64_t key,
                            uint64_t& rays, uint64_t& shadow_rays, uint64_t& diffuse_evals) const;

  const Scene& scene_;
  const Mesh& mesh_;
  const raycast::Raycaster& rc_;
  const SurfaceTables& tables_;
  SimulateStats& stats_;
  int threads_;
  uint64_t seed_;
  float eps_;
};

}  // namespace wtex::sim
