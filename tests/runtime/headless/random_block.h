// One coefficient block with `entries` random nonzeros (fixed seed) over an
// 8x8 patch and the given sampling axes, serialized and parsed back: the
// input of the CPU decode-path tests.
#pragma once

#include <random>
#include <set>
#include <vector>

#include "common/container/coefficients_section.h"

namespace wtex_test {

struct RandomBlock {
  std::vector<uint8_t> payload;
  wtex::container::CoefficientsView view;
};

// `axes` are the 8x8 patch axes followed by the sampling axes.
inline RandomBlock make_random_block(uint32_t entries, std::vector<wtex::container::CoefficientAxis> axes,
                                     wtex::container::BlockDecomposition decomposition) {
  namespace wc = wtex::container;
  wc::CoefficientSet set;
  set.encoding = wc::EntryEncoding::Float32;
  set.channels = 1;
  set.decomposition = decomposition;
  set.axes = std::move(axes);
  uint32_t samples = 1;
  for (size_t a = 2; a < set.axes.size(); ++a) samples *= set.axes[a].length;
  const uint32_t patch = set.axes[0].length * set.axes[1].length;
  auto layout = wc::make_index_layout(set.axes).value();
  wc::CoefficientBlock b;
  std::mt19937 rng(7);
  std::uniform_int_distribution<uint32_t> pos(0, patch * samples - 1);
  std::normal_distribution<float> val(0.0f, 1.0f);
  std::set<uint32_t> used;
  while (used.size() < entries) used.insert(pos(rng));
  for (uint32_t p : used) {
    const uint32_t s = p % samples, xy = p / samples;
    b.indices.push_back(wc::pack_index(layout, xy / set.axes[1].length, xy % set.axes[1].length, s));
    b.values.push_back(val(rng));
  }
  set.blocks.push_back(b);
  RandomBlock f;
  f.payload = wc::serialize_coefficients(set).value();
  f.view = wc::parse_coefficients(f.payload, "test").value();
  return f;
}

}  // namespace wtex_test
