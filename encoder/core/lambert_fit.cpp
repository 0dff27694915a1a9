#include "encoder/core/lambert_fit.h"

#include <algorithm>
#include <limits>

namespace wtex::encoder {

LambertTexel solve_lambert(const LambertAccumulator& acc) {
  LambertTexel t;
  if (acc.samples == 0) return t;
  for (int c = 0; c < 3; ++c) {
    // Σ S² = 0 means every sample had zero shading: the albedo is unobservable.
    const double k = acc.s_dot_s[c] > 0.0 ? acc.s_dot_i[c] / acc.s_dot_s[c] : 0.0;
    // Clamp to [0, FLT_MAX]: noise can push the estimate below 0, and an
    // albedo beyond fp32 (a bright value under a grazing 1e-20 shading)
    // would otherwise become Inf in the float atlas.
    t.kd[c] = static_cast<float>(std::clamp(k, 0.0, static_cast<double>(std::numeric_limits<float>::max())));
  }
  t.measured = true;
  return t;
}

namespace {

// One patch of side m whose texels start at `first`: repeated 4-neighbour
// averaging from its measured texels, or the global mean when it has none.
size_t fill_patch(std::vector<LambertTexel>& texels, const std::vector<bool>& usable, size_t first, int m,
                  const glm::vec3& global_mean, std::vector<char>& known) {
  const size_t per = static_cast<size_t>(m) * m;
  LambertTexel* patch = &texels[first];
  known.assign(per, 0);
  bool any = false, missing = false;
  for (size_t i = 0; i < per; ++i) {
    known[i] = usable[first + i] && patch[i].measured;
    any |= known[i] != 0;
    missing |= usable[first + i] && !patch[i].measured;
  }
  if (!missing) return 0;
  size_t filled = 0;
  if (!any) {
    for (size_t i = 0; i < per; ++i)
      if (usable[first + i]) {
        patch[i].kd = global_mean;
        ++filled;
      }
    return filled;
  }
  // Grow the known region ring by ring; m passes always suffice in an m×m patch.
  for (int pass = 0; pass < 2 * m; ++pass) {
    std::vector<char> next = known;
    bool progress = false;
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) {
        const size_t i = static_cast<size_t>(y) * m + x;
        if (known[i] || !usable[first + i]) continue;
        glm::vec3 sum(0.0f);
        int n = 0;
        const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int nx = x + dx[k], ny = y + dy[k];
          if (nx < 0 || ny < 0 || nx >= m || ny >= m) continue;
          const size_t j = static_cast<size_t>(ny) * m + nx;
          if (known[j]) {
            sum += patch[j].kd;
            ++n;
          }
        }
        if (n > 0) {
          patch[i].kd = sum / static_cast<float>(n);  // n > 0 checked
          next[i] = 1;
          ++filled;
          progress = true;
        }
      }
    known.swap(next);
    if (!progress) break;
  }
  return filled;
}

// With no measured texel anywhere the fill value is 0 (an all-black object).
glm::vec3 measured_mean(const std::vector<LambertTexel>& texels, const std::vector<bool>& usable) {
  glm::dvec3 sum(0.0);
  size_t n = 0;
  for (size_t i = 0; i < texels.size(); ++i)
    if (usable[i] && texels[i].measured) {
      sum += glm::dvec3(texels[i].kd);
      ++n;
    }
  return n ? glm::vec3(sum / static_cast<double>(n)) : glm::vec3(0.0f);  // n > 0 checked
}

}  // namespace

size_t fill_unmeasured_texels(std::vector<LambertTexel>& texels, const std::vector<bool>& usable, int m) {
  const size_t per = static_cast<size_t>(m) * m;
  const size_t faces = per == 0 ? 0 : texels.size() / per;  // per == 0: no patches to fill
  const glm::vec3 mean = measured_mean(texels, usable);
  std::vector<char> known;
  size_t filled = 0;
  for (size_t f = 0; f < faces; ++f) filled += fill_patch(texels, usable, f * per, m, mean, known);
  return filled;
}

size_t fill_unmeasured_texels(std::vector<LambertTexel>& texels, const std::vector<bool>& usable,
                              const AtlasLayout& atlas) {
  const glm::vec3 mean = measured_mean(texels, usable);
  std::vector<char> known;
  size_t filled = 0;
  for (size_t f = 0; f < atlas.faces; ++f) filled += fill_patch(texels, usable, atlas.first_texel(f), atlas.side(f), mean, known);
  return filled;
}

}  // namespace wtex::encoder
