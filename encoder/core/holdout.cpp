#include "encoder/core/holdout.h"

#include <charconv>
#include <cmath>

namespace wtex::encoder {

Result<HoldoutSpec> parse_holdout(const std::string& text) {
  const std::string key = "every=";
  HoldoutSpec spec;
  const char* end = text.data() + text.size();
  if (text.rfind(key, 0) != 0 ||
      std::from_chars(text.data() + key.size(), end, spec.every).ptr != end || spec.every < 2)
    return make_error(ErrorCode::InvalidArgument,
                      "--holdout '" + text + "': expected every=K with an integer K >= 2 (e.g. every=2)");
  return spec;
}

Result<Session> holdout_training_session(const Session& full, const HoldoutSpec& spec, const std::string& what) {
  if (!spec.enabled()) return full;
  if (full.axes.empty())
    return make_error(ErrorCode::InvalidArgument, what + ": --holdout needs a sampling axis, and the session has none");
  const SamplingAxis& axis = full.axes[0];
  const int n = static_cast<int>(axis.values.size());
  const int kept = (n + spec.every - 1) / spec.every;  // every >= 2
  if (kept < 2)
    return make_error(ErrorCode::InvalidArgument, what + ": --holdout every=" + std::to_string(spec.every) + " keeps " +
                                                      std::to_string(kept) + " of the " + std::to_string(n) +
                                                      " samples of axis '" + axis.name + "'; interpolation needs two");
  if (axis.periodic && n % spec.every != 0)
    return make_error(ErrorCode::InvalidArgument,
                      what + ": periodic axis '" + axis.name + "' has " + std::to_string(n) +
                          " samples, not a multiple of " + std::to_string(spec.every) +
                          ": the kept samples would not be evenly spaced around the period");
  Session out = full;
  out.axes[0].values.clear();
  for (int i = 0; i < n; i += spec.every) out.axes[0].values.push_back(axis.values[static_cast<size_t>(i)]);
  out.images.clear();
  std::vector<std::string> noise_free;
  const bool has_noise_free = full.ground_truth && !full.ground_truth->noise_free_images.empty();
  for (size_t i = 0; i < full.images.size(); ++i) {
    ImageEntry e = full.images[i];
    if (e.indices.empty() || spec.held_out(e.indices[0])) continue;
    e.indices[0] /= spec.every;
    out.images.push_back(std::move(e));
    if (has_noise_free && i < full.ground_truth->noise_free_images.size())
      noise_free.push_back(full.ground_truth->noise_free_images[i]);
  }
  if (has_noise_free) out.ground_truth->noise_free_images = std::move(noise_free);
  return out;
}

Result<std::vector<std::vector<decode::GridWeight>>> session_grid_weights(
    const Session& full, const std::vector<container::SamplingAxis>& caxes, const std::string& what) {
  if (caxes.size() != full.axes.size())
    return make_error(ErrorCode::InvalidData, what + ": the container has " + std::to_string(caxes.size()) +
                                                  " sampling axes but the session has " +
                                                  std::to_string(full.axes.size()));
  for (size_t a = 0; a < caxes.size(); ++a) {
    if (caxes[a].name != full.axes[a].name || caxes[a].values.size() > full.axes[a].values.size())
      return make_error(ErrorCode::InvalidData, what + ": container axis " + std::to_string(a) + " ('" + caxes[a].name +
                                                    "', " + std::to_string(caxes[a].values.size()) +
                                                    " samples) is not the session's axis '" + full.axes[a].name + "'");
  }
  const size_t points = grid_point_count(full);
  std::vector<std::vector<decode::GridWeight>> weights(points);
  std::vector<double> positions(full.axes.size());
  for (size_t g = 0; g < points; ++g) {
    // Row-major: the last axis varies fastest.
    size_t rest = g;
    for (size_t a = full.axes.size(); a-- > 0;) {
      const size_t len = full.axes[a].values.size();  // >= 1 (validated session)
      positions[a] = full.axes[a].values[rest % len];
      rest /= len;
    }
    auto w = decode::interpolation_weights(caxes, positions);
    if (!w.ok()) return make_error(w.error().code(), what + ": " + w.error().detail());
    weights[g] = std::move(w.value());
  }
  return weights;
}

void expand_to_session_grid(const std::vector<float>& block, size_t container_grid,
                            const std::vector<std::vector<decode::GridWeight>>& weights, std::vector<float>& out) {
  const size_t session_grid = weights.size();
  const size_t texels = container_grid > 0 ? block.size() / container_grid : 0;  // container_grid = 0: empty axes
  out.assign(texels * session_grid, 0.0f);
  for (size_t t = 0; t < texels; ++t) {
    const float* in = block.data() + t * container_grid;
    float* o = out.data() + t * session_grid;
    for (size_t g = 0; g < session_grid; ++g) {
      float v = 0;
      for (const decode::GridWeight& w : weights[g]) v += w.weight * in[w.flat_index];
      o[g] = v;
    }
  }
}

}  // namespace wtex::encoder
