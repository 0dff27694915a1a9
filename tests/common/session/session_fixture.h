// A small, valid turntable session built in code, shared by the session
// tests: 4 views at 90 degrees, 2 polarizer angles, 8x6 RGB EXR images, one
// camera-frame light, a tetrahedron mesh.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/session/session_io.h"

namespace wtex_test {

inline wtex::Mesh tetrahedron() {
  wtex::Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  m.normals = wtex::compute_area_weighted_normals(m.positions, m.indices);
  return m;
}

inline std::string view_file(int view, int pol) {
  char name[64];
  std::snprintf(name, sizeof(name), "view_%02d_pol%03d.exr", view, pol);
  return name;
}

inline wtex::Session turntable_session() {
  wtex::Session s;
  s.kind = wtex::SessionKind::Image;
  s.mesh_file = "mesh.gltf";
  wtex::Camera cam;
  cam.intrinsics = {600.0, 610.0, 4.0, 3.0, 8, 6};
  wtex::Turntable t;
  t.axis = {0, 1, 0};
  t.centre = {0.25, 0, 0.125};
  t.base_pose = glm::dmat4(1.0);
  t.base_pose[3] = glm::dvec4(0.1, -0.2, 3.0, 1.0);  // translation column
  t.angles_deg = {0, 90, 180, 270};
  cam.turntable = t;
  s.camera = cam;
  s.lights = {{glm::dvec3(0.5, -1.0, 0.0), wtex::LightFrame::Camera, glm::dvec3(10, 9, 8)}};
  s.axes = {{"turntable_deg", {0, 90, 180, 270}, true, "deg"}};
  const int pols[2] = {0, 90};
  for (int v = 0; v < 4; ++v)
    for (int p : pols) {
      wtex::ImageEntry e;
      e.file = view_file(v, p);
      e.indices = {v};
      e.polarizer_deg = p;
      e.exposure = 0.5 + v;
      e.view = v;
      e.lights = {0};
      s.images.push_back(e);
    }
  s.calibration = {{"source", "unit test"}};
  return s;
}

inline wtex::ImageF test_image(int seed, int w = 8, int h = 6) {
  wtex::ImageF img(w, h, 3);
  for (size_t i = 0; i < img.data.size(); ++i)
    img.data[i] = static_cast<float>((i * 37 + static_cast<size_t>(seed) * 101) % 997) / 997.0f;
  return img;
}

inline std::vector<wtex::ImageF> test_images(const wtex::Session& s) {
  std::vector<wtex::ImageF> out;
  for (size_t i = 0; i < s.images.size(); ++i) out.push_back(test_image(static_cast<int>(i)));
  return out;
}

// Writes the fixture session to `dir` (must not exist).
inline void write_fixture(const wtex::Session& s, const std::filesystem::path& dir) {
  const wtex::Mesh mesh = tetrahedron();
  auto st = wtex::write_session(s, dir, &mesh, test_images(s));
  ASSERT_TRUE(st.ok()) << st.error().message();
}

inline void edit_json(const std::filesystem::path& dir,
                      const std::function<void(nlohmann::json&)>& edit) {
  const auto path = dir / "session.json";
  nlohmann::json j;
  {
    std::ifstream in(path);
    j = nlohmann::json::parse(in);
  }
  edit(j);
  std::ofstream(path) << j.dump(2);
}

}  // namespace wtex_test
