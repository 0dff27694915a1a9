#include "encoder/core/texel_session.h"

#include <limits>

#include "common/session/session_io.h"
#include "encoder/core/texel_stream.h"

namespace wtex::encoder {

namespace {

// Corners 0, 1, 2 of the unit square in z = 0: the parallelogram the square
// patch maps onto (texel x along +x, y along +y, normal +z).
Mesh patch_mesh() {
  Mesh m;
  m.positions = {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};
  m.normals.assign(3, glm::vec3(0, 0, 1));
  m.texcoords = {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1)};
  m.indices = {0, 1, 2};
  return m;
}

// One grid point per combination of axis values; grid point g is "view" g
// with the session's one light on.
CaptureGrid texel_grid(const Session& session) {
  CaptureGrid grid;
  size_t points = 1;
  for (const SamplingAxis& a : session.axes) {
    grid.axis_sizes.push_back(a.values.size());
    grid.periodic.push_back(a.periodic);
    points *= a.values.size();  // session validation bounds the product
  }
  grid.points.resize(points);
  for (size_t g = 0; g < points; ++g) {
    grid.points[g].view = g;
    grid.points[g].lights = {0};
    grid.points[g].polarizer_deg = session.texel->polarizer_deg;
    grid.points[g].saturation = std::numeric_limits<float>::infinity();
  }
  return grid;
}

// Every texel at the origin, normal +z: the view and light directions of
// the grid are then exact (texel_stream.h, fill_texel_views).
TexelGeometry patch_geometry(const AtlasLayout& atlas) {
  TexelGeometry g;
  g.atlas = atlas;
  const size_t n = atlas.texel_count();
  g.position.assign(n, glm::vec3(0.0f));
  g.normal.assign(n, glm::vec3(0, 0, 1));
  g.face_normal = {glm::vec3(0, 0, 1)};
  g.flags.assign(n, kTexelUsed);
  return g;
}

Status check_patch(const Session& session, int m, const std::string& what) {
  const std::vector<long long>& shape = session.texel->shape;
  const size_t rank = shape.size();
  // The session validator checks the rank: axes…, polarizer, height, width, channels.
  const long long h = shape[rank - 3], w = shape[rank - 2], c = shape[rank - 1];
  if (c != 3)
    return make_error(ErrorCode::InvalidArgument, what + ": the texel tensor has " + std::to_string(c) +
                                                      " channels; the encoder codes RGB (3)");
  if (h != w)
    return make_error(ErrorCode::InvalidArgument, what + ": the texel patch is " + std::to_string(h) + "x" +
                                                      std::to_string(w) + "; the encoder needs a square patch");
  if (h != m)
    return make_error(ErrorCode::InvalidArgument, what + ": the texel patch is " + std::to_string(h) + "x" +
                                                      std::to_string(w) + ": pass --patch-size " + std::to_string(h));
  return ok_status();
}

}  // namespace

Status prepare_texel_session(SampledSession& s, const SamplingOptions& o, int threads) {
  const std::string what = (s.session.dir / kSessionFileName).string();
  if (o.holdout.enabled())
    return make_error(ErrorCode::Unsupported, what + ": --holdout takes images of an image session; a texel session "
                                                     "has none");
  WTEX_TRY(check_patch(s.session, o.patch_size, what));
  s.mesh = patch_mesh();
  s.grid = texel_grid(s.session);
  auto atlas = make_atlas_layout(1, o.patch_size);
  if (!atlas.ok()) return atlas.error();
  AtlasLayout layout = atlas.value();
  layout.square_patches = true;
  s.geometry = patch_geometry(layout);
  s.setup.grid = &s.grid;
  s.setup.geometry = &s.geometry;
  WTEX_TRY(fill_texel_views(s.session, s.grid, what, s.setup));
  auto stream = TexelStream::open(s.session.dir / s.session.texel->file, s.grid, s.session.texel->polarizer_deg,
                                  o.patch_size, threads);
  if (!stream.ok()) return stream.error();
  s.stats.masked_samples = stream.value()->masked_samples();
  s.texel_stream = std::move(stream.value());
  if (s.texel_stream->valid_samples() == 0)
    return make_error(ErrorCode::InvalidData, what + ": no sample of the texel tensor is finite");
  return ok_status();
}

}  // namespace wtex::encoder
