#include "encoder/core/image_space_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "common/core/parallel.h"
#include "common/decode/patch_lookup.h"
#include "common/image/exr_io.h"

namespace wtex::encoder {

namespace {

struct PixelHit {
  uint32_t grid;
  uint32_t pixel;  // y·width + x
};

// Barycentric (s, t) of p on triangle (a, b, c): p ≈ a + s(b − a) + t(c − a),
// by least squares in the triangle's plane. False for a zero-area triangle.
bool barycentric(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, float& s, float& t) {
  const glm::vec3 e1 = b - a, e2 = c - a, d = p - a;
  const float d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
  const float det = d11 * d22 - d12 * d12;
  if (!(det > 1e-20f * d11 * d22) || !(det > 0)) return false;  // degenerate: no unique coordinates
  const float r1 = glm::dot(d, e1), r2 = glm::dot(d, e2);
  s = (d22 * r1 - d12 * r2) / det;
  t = (d11 * r2 - d12 * r1) / det;
  return true;
}

}  // namespace

Result<std::vector<ImageScore>> score_image_space(const SampledSession& s, const std::vector<glm::vec3>& albedo,
                                                  const SpecularLobe& lobe, const ResidualSource& residual,
                                                  const std::filesystem::path& render_dir, int threads) {
  const CaptureGrid& grid = s.grid;
  const size_t G = grid.size();
  const size_t faces = s.geometry.atlas.faces;
  const Intrinsics& k = s.setup.intrinsics;
  if (s.images.size() != s.session.images.size())
    return make_error(ErrorCode::InvalidArgument, "image-space scoring needs the session images in memory");

  // Which pixels of which grid point see which face.
  std::vector<std::vector<PixelHit>> hits(faces);
  for (size_t g = 0; g < G; ++g) {
    const DepthMap& d = s.depth[grid.points[g].view];
    for (size_t i = 0; i < d.face.size(); ++i)
      if (d.face[i] < faces) hits[d.face[i]].push_back({static_cast<uint32_t>(g), static_cast<uint32_t>(i)});
  }
  std::vector<std::vector<glm::vec3>> renders;
  if (!render_dir.empty()) renders.assign(G, std::vector<glm::vec3>(static_cast<size_t>(k.width) * k.height, glm::vec3(0.0f)));

  std::vector<std::vector<ImageScore>> per_face(faces, std::vector<ImageScore>(G));
  Status rendered = wtex::parallel_for_status(
      faces,
      [&](size_t b, size_t e) -> Status {
        ObservationGeometry geo;
        std::vector<float> res[3];
        std::vector<float> pol;
        for (size_t f = b; f < e; ++f) {
          if (hits[f].empty()) continue;
          for (uint32_t c = 0; c < 3; ++c) {
            auto r = residual(f, c);
            if (!r.ok()) return r.error();
            res[c] = std::move(r.value());
          }
          const int m = s.geometry.atlas.side(f);
          const uint32_t i0 = s.mesh.indices[3 * f], i1 = s.mesh.indices[3 * f + 1], i2 = s.mesh.indices[3 * f + 2];
          const glm::vec3 a = s.mesh.positions[i0], bb = s.mesh.positions[i1], cc = s.mesh.positions[i2];
          for (const PixelHit& h : hits[f]) {
            const GridPoint& gp = grid.points[h.grid];
            const DepthMap& d = s.depth[gp.view];
            const int px = static_cast<int>(h.pixel % static_cast<uint32_t>(d.width));
            const int py = static_cast<int>(h.pixel / static_cast<uint32_t>(d.width));
            // The surface point this pixel's centre sees, back-projected from its depth.
            const double z = d.z[h.pixel];
            const glm::dvec4 pc((px + 0.5 - k.cx) / k.fx * z, (py + 0.5 - k.cy) / k.fy * z, z, 1.0);
            const glm::vec3 p(glm::inverse(s.setup.view_poses[gp.view]) * pc);
            float bs = 0, bt = 0;
            if (!barycentric(p, a, bb, cc, bs, bt)) continue;
            const glm::vec3 n = glm::normalize((1 - bs - bt) * s.mesh.normals[i0] + bs * s.mesh.normals[i1] + bt * s.mesh.normals[i2]);
            if (!std::isfinite(n.x)) continue;  // normals cancelling out: no shading direction
            const float u = bs * static_cast<float>(m), v = bt * static_cast<float>(m);
            const glm::vec3 kd = decode::patch_bilinear(m, u, v, [&](int x, int y) { return albedo[s.geometry.index(f, x, y)]; });
            observation_geometry(p, n, s.setup.view_centres[gp.view], s.setup.lights[h.grid], nullptr, lobe.model, lobe.eta, geo);
            glm::vec3 pred = evaluate_reflection(kd, lobe, geo);
            for (int c = 0; c < 3; ++c)
              if (!res[c].empty())
                pred[c] += decode::patch_bilinear(m, u, v, [&](int x, int y) {
                  return res[c][(static_cast<size_t>(x) * m + y) * G + h.grid];
                });
            // The input at this pixel, separated like the texel samples.
            glm::vec3 truth(0.0f);
            bool usable = true;
            pol.resize(gp.images.size());
            for (int c = 0; c < 3 && usable; ++c) {
              for (size_t q = 0; q < gp.images.size(); ++q) {
                const ImageF& img = s.images[gp.images[q]];
                pol[q] = img.at(px, py, img.channels >= 3 ? c : 0);
                if (!(pol[q] < gp.saturation)) usable = false;
              }
              const Separated sep = grid.separators[h.grid].separate(pol.data());
              truth[c] = sep.diffuse + sep.specular;
            }
            if (!usable) continue;
            ImageScore& sc = per_face[f][h.grid];
            for (int c = 0; c < 3; ++c) {
              const double dd = static_cast<double>(pred[c]) - truth[c];
              sc.squared_error += dd * dd;
            }
            sc.values += 3;
            if (!renders.empty()) renders[h.grid][h.pixel] = pred;
          }
        }
        return ok_status();
      },
      threads);
  if (!rendered.ok()) return rendered.error();
  std::vector<ImageScore> out(G);
  for (size_t f = 0; f < faces; ++f)
    for (size_t g = 0; g < G; ++g) {
      out[g].squared_error += per_face[f][g].squared_error;
      out[g].values += per_face[f][g].values;
    }
  if (!render_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(render_dir, ec);
    if (ec) return make_error(ErrorCode::Io, render_dir.string() + ": cannot create: " + ec.message());
    for (size_t g = 0; g < G; ++g) {
      ImageF img(k.width, k.height, 3);
      for (size_t i = 0; i < renders[g].size(); ++i)
        for (int c = 0; c < 3; ++c) img.data[i * 3 + c] = std::isfinite(renders[g][i][c]) ? renders[g][i][c] : 0.0f;
      char name[32];
      std::snprintf(name, sizeof name, "grid_%04zu.exr", g);
      WTEX_TRY(write_exr(img, render_dir / name));
    }
  }
  return out;
}

}  // namespace wtex::encoder
