// The small, valid session folder the session fuzz target validates its
// inputs against (and make_seeds writes the seed session.json from): 4
// turntable views x 2 polarizer angles of 8x6 RGB EXR exposures, a
// tetrahedron mesh, a ground-truth albedo, and texels.npy / texels_3axis.npy
// for texel-kind inputs. Built in code so that nothing binary is committed for it.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "common/session/session_io.h"
#include "common/tensor/npy.h"

namespace wtex_fuzz {

inline wtex::Session template_session() {
  wtex::Session s;
  s.kind = wtex::SessionKind::Image;
  s.mesh_file = "mesh.gltf";
  wtex::Camera cam;
  cam.intrinsics = {600.0, 610.0, 4.0, 3.0, 8, 6};
  wtex::Turntable t;
  t.angles_deg = {0, 90, 180, 270};
  t.base_pose[3] = glm::dvec4(0.1, -0.2, 3.0, 1.0);  // translation column
  cam.turntable = t;
  s.camera = cam;
  s.lights = {{glm::dvec3(0.5, -1.0, 0.0), wtex::LightFrame::Camera, glm::dvec3(10, 9, 8)}};
  s.axes = {{"turntable_deg", {0, 90, 180, 270}, true, "deg"}};
  for (int v = 0; v < 4; ++v)
    for (int p : {0, 90}) {
      wtex::ImageEntry e;
      char name[64];
      std::snprintf(name, sizeof(name), "view_%02d_pol%03d.exr", v, p);
      e.file = name;
      e.indices = {v};
      e.polarizer_deg = p;
      e.exposure = 0.5 + v;
      e.view = v;
      e.lights = {0};
      s.images.push_back(e);
    }
  wtex::GroundTruth gt;
  gt.albedo_file = "truth/albedo.exr";
  s.ground_truth = gt;
  return s;
}

// Writes the template into `dir` (which must not exist). Returns false on
// any failure (the caller aborts: the fuzz target would be meaningless).
inline bool write_template_session(const std::filesystem::path& dir) {
  const wtex::Session s = template_session();
  wtex::Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  mesh.normals = wtex::compute_area_weighted_normals(mesh.positions, mesh.indices);
  std::vector<wtex::ImageF> images;
  for (size_t i = 0; i < s.images.size(); ++i) {
    wtex::ImageF img(8, 6, 3);
    for (size_t k = 0; k < img.data.size(); ++k)
      img.data[k] = static_cast<float>((k * 37 + i * 101) % 997) / 997.0f;
    images.push_back(img);
  }
  auto writer = wtex::SessionWriter::begin(dir);
  if (!writer.ok() || !writer->write_mesh(s.mesh_file, mesh).ok()) return false;
  for (size_t i = 0; i < images.size(); ++i)
    if (!writer->add_image(s.images[i], images[i]).ok()) return false;
  if (!writer->write_image_file(s.ground_truth->albedo_file, wtex::ImageF(4, 4, 3, 0.5f)).ok()) return false;
  if (!writer->finish(s).ok()) return false;
  // The texel-kind seeds declare texels.npy of shape (4, 2, 4, 4, 3) and
  // texels_3axis.npy of shape (2, 2, 2, 2, 4, 4, 3).
  wtex::Tensor<float> texels(wtex::Shape{4, 2, 4, 4, 3}, std::vector<float>(4 * 2 * 4 * 4 * 3, 0.25f));
  wtex::Tensor<float> texels_3axis(wtex::Shape{2, 2, 2, 2, 4, 4, 3}, std::vector<float>(16 * 4 * 4 * 3, 0.25f));
  return wtex::write_npy(dir / "texels.npy", texels).ok() && wtex::write_npy(dir / "texels_3axis.npy", texels_3axis).ok();
}

}  // namespace wtex_fuzz
