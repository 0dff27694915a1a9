#include "runtime/window/captured_photo.h"

#include "common/session/session_io.h"
#include "encoder/core/capture_grid.h"

namespace wtex::runtime::window {

namespace {

// The grid point asked for, or the first one captured from `view`.
Result<size_t> photo_point(const encoder::CaptureGrid& grid, uint32_t view, int64_t grid_point,
                           const std::string& where) {
  if (grid_point >= 0 && size_t(grid_point) < grid.size()) return size_t(grid_point);
  if (grid_point < 0)
    for (size_t g = 0; g < grid.size(); ++g)
      if (grid.points[g].view == view) return g;
  return make_error(ErrorCode::NotFound, where + "no image of captured view " + std::to_string(view));
}

}  // namespace

Result<ImageF> captured_photograph(const Session& session, uint32_t view, int64_t grid_point) {
  const std::string where = session.dir.string() + ": ";
  auto grid = encoder::build_capture_grid(session, session.dir.string());
  if (!grid) return grid.error();
  auto g = photo_point(grid.value(), view, grid_point, where);
  if (!g) return g.error();
  std::vector<ImageF> pol;
  for (size_t i : grid->points[g.value()].images) {
    auto img = load_session_image(session, i);
    if (!img) return img.error();
    pol.push_back(std::move(img.value()));
  }
  const encoder::PolarizerSeparator& sep = grid->separators[g.value()];
  ImageF out{pol[0].width, pol[0].height, 3};  // a point has an image; load_session_image checked the sizes
  std::vector<float> values(pol.size());
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c) {
        for (size_t q = 0; q < pol.size(); ++q) values[q] = pol[q].at(x, y, pol[q].channels >= 3 ? c : 0);
        const encoder::Separated s = sep.separate(values.data());
        out.at(x, y, c) = s.diffuse + s.specular;
      }
  return out;
}

}  // namespace wtex::runtime::window
