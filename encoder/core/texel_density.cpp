#include "encoder/core/texel_density.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numeric>
#include <string>

#include "common/core/parallel.h"

namespace wtex::encoder {

namespace {

// A convex polygon of at most 7 vertices: a triangle clipped by the four
// sides of the image gains at most one vertex per side. Held in place: the
// loop runs faces × views times (36 M at a million faces).
struct SmallPolygon {
  std::array<glm::dvec2, 8> v;
  size_t n = 0;
};

// Twice the signed area of the 2-D polygon (shoelace).
double polygon_area2(const SmallPolygon& p) {
  double a = 0;
  for (size_t i = 0; i < p.n; ++i) {
    const glm::dvec2& u = p.v[i];
    const glm::dvec2& w = p.v[(i + 1) % p.n];
    a += u.x * w.y - w.x * u.y;
  }
  return a;
}

// Sutherland–Hodgman clip of a polygon to one half plane n·p <= d.
SmallPolygon clip_half_plane(const SmallPolygon& in, glm::dvec2 n, double d) {
  SmallPolygon out;
  for (size_t i = 0; i < in.n; ++i) {
    const glm::dvec2& a = in.v[i];
    const glm::dvec2& b = in.v[(i + 1) % in.n];
    const double da = glm::dot(n, a) - d, db = glm::dot(n, b) - d;
    if (da <= 0) out.v[out.n++] = a;
    // da and db have opposite signs here, so da − db is not zero.
    if ((da <= 0) != (db <= 0)) out.v[out.n++] = a + (b - a) * (da / (da - db));
  }
  return out;
}

// Area in pixels of a projected triangle inside the w × h image. A triangle
// inside the image clips to itself, so its area is taken directly (the same
// vertices in the same order: the same value).
double clipped_area_px(const std::array<glm::dvec2, 3>& px, double w, double h) {
  SmallPolygon tri;
  for (const glm::dvec2& p : px) tri.v[tri.n++] = p;
  const bool inside = std::all_of(px.begin(), px.end(),
                                  [&](const glm::dvec2& p) { return p.x >= 0 && p.x <= w && p.y >= 0 && p.y <= h; });
  if (!inside) {
    tri = clip_half_plane(tri, {-1, 0}, 0);
    tri = clip_half_plane(tri, {1, 0}, w);
    tri = clip_half_plane(tri, {0, -1}, 0);
    tri = clip_half_plane(tri, {0, 1}, h);
  }
  return tri.n < 3 ? 0.0 : 0.5 * std::fabs(polygon_area2(tri));
}

// The face's area in pixels in one view, 0 when it is behind the camera or
// turned away (camera looks down +z; counter-clockwise triangles are front).
double view_footprint(const Mesh& mesh, size_t f, const Intrinsics& k, const glm::dmat4& pose) {
  std::array<glm::dvec3, 3> c;
  std::array<glm::dvec2, 3> px;
  for (int i = 0; i < 3; ++i) {
    c[i] = glm::dvec3(pose * glm::dvec4(glm::dvec3(mesh.positions[mesh.indices[3 * f + i]]), 1.0));
    if (!(c[i].z > 1e-9)) return 0.0;  // behind the camera: the projection below would divide by ~0
    px[i] = {k.fx * c[i].x / c[i].z + k.cx, k.fy * c[i].y / c[i].z + k.cy};
  }
  const glm::dvec3 normal = glm::cross(c[1] - c[0], c[2] - c[0]);
  if (glm::dot(normal, c[0]) >= 0) return 0.0;  // back-facing: the camera sees its other side
  return clipped_area_px(px, k.width, k.height);
}

}  // namespace

std::vector<double> face_footprints_px(const Mesh& mesh, const Intrinsics& k, const std::vector<glm::dmat4>& poses,
                                       int threads) {
  std::vector<double> best(mesh.triangle_count(), 0.0);
  // Each face's maximum over the views is its own: faces run in parallel.
  wtex::parallel_for(
      best.size(),
      [&](size_t b, size_t e) {
        for (size_t f = b; f < e; ++f)
          for (const glm::dmat4& pose : poses) best[f] = std::max(best[f], view_footprint(mesh, f, k, pose));
      },
      threads);
  return best;
}

int auto_patch_side(double pixels, double texels_per_pixel) {
  const double texels = pixels * texels_per_pixel;
  if (!(texels > 0) || !std::isfinite(texels)) return kMinAutoSide;
  int best = kMinAutoSide;
  double best_gap = INFINITY;
  for (int m = kMinAutoSide; m <= kMaxAutoSide; m *= 2) {
    // texels > 0 and finite, and m(m+1)/2 >= 3, so the log is finite.
    const double gap = std::fabs(std::log(texels / (0.5 * m * (m + 1))));
    if (gap < best_gap) best_gap = gap, best = m;
  }
  return best;
}

std::vector<uint32_t> auto_patch_sides(const std::vector<double>& footprints_px, double texels_per_pixel) {
  std::vector<uint32_t> sides;
  sides.reserve(footprints_px.size());
  for (double p : footprints_px) sides.push_back(static_cast<uint32_t>(auto_patch_side(p, texels_per_pixel)));
  return sides;
}

Result<MixedAtlas> pack_mixed_atlas(const std::vector<uint32_t>& sides, uint32_t min_cell) {
  if (sides.empty()) return make_error(ErrorCode::InvalidArgument, "atlas for a mesh with no faces");
  if (min_cell != 0 && !std::has_single_bit(min_cell))
    return make_error(ErrorCode::InvalidArgument, "atlas cell " + std::to_string(min_cell) + " is not a power of two");
  MixedAtlas a;
  uint64_t area = 0;
  for (uint32_t s : sides) {
    if (s < 2 || !std::has_single_bit(s))
      return make_error(ErrorCode::InvalidArgument, "patch side " + std::to_string(s) + " is not a power of two >= 2");
    a.largest = std::max(a.largest, s);
    area += uint64_t{s} * s;
  }
  a.cell = std::max(a.largest, min_cell);
  const uint64_t cell = uint64_t{a.cell} * a.cell;
  // cell >= 4; the sides and the cell are powers of two, so the patches tile
  // whole cells except the last one.
  const uint64_t cells = (area + cell - 1) / cell;
  const uint64_t columns = static_cast<uint64_t>(std::ceil(std::sqrt(static_cast<double>(cells))));
  const uint64_t rows = (cells + columns - 1) / columns;  // columns >= 1
  a.width = static_cast<uint32_t>(columns * a.cell);
  a.height = static_cast<uint32_t>(rows * a.cell);
  std::vector<size_t> order(sides.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return sides[x] > sides[y]; });
  // Largest first: the running offset `used` (in texels of area) is always a
  // multiple of the current side², so a Morton (Z-order) position inside the
  // cell keeps every patch aligned to its own side and disjoint from the rest.
  a.origins.resize(sides.size());
  uint64_t used = 0;
  for (size_t f : order) {
    const uint64_t c = used / cell, inside = (used % cell);
    uint32_t x = 0, y = 0;
    // De-interleave the Morton index of the texel at `inside`.
    for (int bit = 0; bit < 32; ++bit) {
      x |= static_cast<uint32_t>((inside >> (2 * bit)) & 1u) << bit;
      y |= static_cast<uint32_t>((inside >> (2 * bit + 1)) & 1u) << bit;
    }
    a.origins[f] = {static_cast<uint32_t>((c % columns) * a.cell) + x, static_cast<uint32_t>((c / columns) * a.cell) + y};
    used += uint64_t{sides[f]} * sides[f];
  }
  return a;
}

uint64_t used_texel_count(const std::vector<uint32_t>& sides) {
  uint64_t n = 0;
  for (uint32_t s : sides) n += uint64_t{s} * (s + 1) / 2;
  return n;
}

}  // namespace wtex::encoder
