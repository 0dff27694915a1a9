#include "runtime/window/captured_photo.h"

#include "common/session/session_io.h"
#include "encoder/core/separation.h"

namespace wtex::runtime::window {

Result<ImageF> captured_photograph(const Session& session, uint32_t view, int64_t grid_point) {
  const std::string where = session.dir.string() + ": ";
  if (grid_point < 0)
    for (const ImageEntry& e : session.images)
      if (e.view == int(view)) {
        grid_point = int64_t(grid_point_index(session, e.indices));
        break;
      }
  std::vector<size_t> images;
  std::vector<double> angles;
  for (size_t i = 0; i < session.images.size(); ++i)
    if (grid_point >= 0 && grid_point_index(session, session.images[i].indices) == size_t(grid_point)) {
      images.push_back(i);
      angles.push_back(session.images[i].polarizer_deg);
    }
  if (images.empty())
    return make_error(ErrorCode::NotFound, where + "no image of captured view " + std::to_string(view));
  auto sep = encoder::PolarizerSeparator::make(angles);
  if (!sep) return make_error(sep.error().code(), where + sep.error().detail());
  std::vector<ImageF> pol;
  for (size_t i : images) {
    auto img = load_session_image(session, i);
    if (!img) return img.error();
    pol.push_back(std::move(img.value()));
  }
  ImageF out{pol[0].width, pol[0].height, 3};  // load_session_image checked every size against the camera
  std::vector<float> values(pol.size());
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c) {
        for (size_t q = 0; q < pol.size(); ++q) values[q] = pol[q].at(x, y, pol[q].channels >= 3 ? c : 0);
        const encoder::Separated s = sep->separate(values.data());
        out.at(x, y, c) = s.diffuse + s.specular;
      }
  return out;
}

}  // namespace wtex::runtime::window
