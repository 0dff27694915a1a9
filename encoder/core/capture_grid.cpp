#include "encoder/core/capture_grid.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

namespace wtex::encoder {

Result<CaptureGrid> build_capture_grid(const Session& session, const std::string& what) {
  CaptureGrid grid;
  for (const SamplingAxis& a : session.axes) {
    grid.axis_sizes.push_back(a.values.size());
    grid.periodic.push_back(a.periodic);
  }
  const size_t n = grid_point_count(session);
  if (n == 0) return make_error(ErrorCode::InvalidData, what + ": the sampling grid is empty");
  grid.points.resize(n);
  std::vector<bool> seen(n, false);
  std::vector<int> all_lights(session.lights.size());
  std::iota(all_lights.begin(), all_lights.end(), 0);

  for (size_t i = 0; i < session.images.size(); ++i) {
    const ImageEntry& e = session.images[i];
    const size_t g = grid_point_index(session, e.indices);
    if (g >= n) return make_error(ErrorCode::OutOfBounds, what + ": images[" + std::to_string(i) + "] is off the grid");
    GridPoint& p = grid.points[g];
    std::vector<int> lights = e.lights.empty() ? all_lights : e.lights;
    std::sort(lights.begin(), lights.end());
    if (!seen[g]) {
      seen[g] = true;
      p.view = static_cast<size_t>(e.view);
      p.lights = lights;
      p.saturation = std::numeric_limits<float>::infinity();
    } else if (p.view != static_cast<size_t>(e.view) || p.lights != lights) {
      return make_error(ErrorCode::InvalidData, what + ": images[" + std::to_string(i) +
                                                    "] has a different view or light set than the other "
                                                    "images of its grid point");
    }
    p.images.push_back(i);
    p.polarizer_deg.push_back(e.polarizer_deg);
    if (e.format == ImageFileFormat::Png && e.exposure > 0) {
      // A PNG code at full scale is clipped; after exposure normalisation
      // (division by the exposure, > 0 checked) full scale is 1/exposure.
      p.saturation = std::min(p.saturation, static_cast<float>(1.0 / e.exposure));
    }
  }
  grid.separators.reserve(n);
  for (size_t g = 0; g < n; ++g) {
    if (!seen[g]) return make_error(ErrorCode::InvalidData, what + ": grid point " + std::to_string(g) + " has no image");
    auto sep = PolarizerSeparator::make(grid.points[g].polarizer_deg);
    if (!sep.ok()) return make_error(ErrorCode::InvalidData, what + ": grid point " + std::to_string(g) + ": " + sep.error().detail());
    grid.separators.push_back(std::move(sep.value()));
  }
  return grid;
}

}  // namespace wtex::encoder
