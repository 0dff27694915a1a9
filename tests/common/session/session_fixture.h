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

// A valid image session over a grid of any rank: axis 0 is a turntable
// (`sizes[0]` views, periodic when they cover 360 degrees), axis 1 (if any)
// picks one of `sizes[1]` lamps, further axes are plain indices. Every grid
// point has a 0 and a 90 degree image; images run over the grid in flat order.
inline wtex::Session grid_session(const std::vector<size_t>& sizes) {
  wtex::Session s = turntable_session();
  s.images.clear();
  s.axes.clear();
  s.camera->turntable->angles_deg.clear();
  for (size_t v = 0; v < sizes[0]; ++v) s.camera->turntable->angles_deg.push_back(360.0 * double(v) / double(sizes[0]));
  s.axes.push_back({"turntable_deg", s.camera->turntable->angles_deg, true, "deg"});
  for (size_t a = 1; a < sizes.size(); ++a) {
    wtex::SamplingAxis ax{a == 1 ? "lamp" : "axis_" + std::to_string(a), {}, false, "index"};
    for (size_t i = 0; i < sizes[a]; ++i) ax.values.push_back(double(i));
    s.axes.push_back(ax);
  }
  const size_t lamps = sizes.size() > 1 ? sizes[1] : 1;
  s.lights.assign(lamps, s.lights[0]);
  for (size_t l = 0; l < lamps; ++l) s.lights[l].position.x += 0.25 * double(l);
  const size_t points = wtex::grid_point_count(s);
  for (size_t g = 0; g < points; ++g) {
    std::vector<int> idx(sizes.size());
    size_t rest = g;  // last axis fastest
    for (size_t a = sizes.size(); a-- > 0;) {
      idx[a] = int(rest % sizes[a]);
      rest /= sizes[a];
    }
    for (int pol : {0, 90}) {
      wtex::ImageEntry e;
      e.file = "g" + std::to_string(g) + "_pol" + std::to_string(pol) + ".exr";
      e.indices = idx;
      e.polarizer_deg = pol;
      e.view = idx[0];
      e.lights = {sizes.size() > 1 ? idx[1] : 0};
      s.images.push_back(e);
    }
  }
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
