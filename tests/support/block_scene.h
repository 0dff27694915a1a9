// A synthetic set of residual blocks for the tests of the encoder's
// coefficient passes and budget solvers (no session, no images).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "common/container/coefficients_section.h"
#include "encoder/core/block_transform.h"
#include "encoder/core/coefficient_passes.h"
#include "encoder/core/residual_blocks.h"
#include "encoder/core/sample_cache.h"

namespace wtex::encoder {

// A capture of `scales.size()` faces, m = 4, a periodic axis of 8 views.
// Every texel of face f sees scales[f] · (a smooth pattern + 1): the raw
// input (BlockContent::Input), so no reflection model is involved. A
// PassContext over synthetic blocks, for the tests of the coefficient passes
// and of the budget solvers.
struct BlockScene {
  AtlasLayout atlas;
  TexelGeometry geometry;
  CaptureGrid grid;
  SamplerSetup setup;
  SampleCache cache;
  ResidualContext residual;
  PatchTransforms transforms;
  BlockTransform transform;  // the one side's
  PassContext ctx;

  // `missing_every` > 0 leaves out every such grid point of every texel
  // (filled, not measured), so that not all of the tensor is measured.
  explicit BlockScene(const std::vector<float>& scales, uint32_t missing_every = 0) {
    const int m = 4;
    atlas = make_atlas_layout(scales.size(), m).value();
    geometry.atlas = atlas;
    grid.axis_sizes = {8};
    grid.periodic = {true};
    grid.points.resize(8);
    setup.grid = &grid;
    setup.geometry = &geometry;
    cache.faces.resize(scales.size());
    for (size_t f = 0; f < scales.size(); ++f)
      for (int y = 0; y < m; ++y)
        for (int x = 0; x + y < m; ++x)
          for (uint32_t g = 0; g < 8; ++g) {
            if (missing_every > 0 && (g + static_cast<uint32_t>(x)) % missing_every == 0) continue;
            CachedSample s;
            s.texel = uint32_t(y * m + x);
            s.grid = g;
            const float v = scales[f] * (1.0f + 0.5f * std::sin(0.7f * x + 0.3f * y + 0.785f * g));
            s.diffuse = glm::vec3(v, 0.5f * v, -0.75f * v);  // no two channels of equal magnitude
            cache.faces[f].push_back(s);
          }
    residual.setup = &setup;
    residual.content = BlockContent::Input;
    transforms = PatchTransforms::make(geometry.atlas, grid, TransformOptions{}).value();
    transform = transforms.section();
    ctx.residual = &residual;
    ctx.samples = &cache;
    ctx.transforms = &transforms;
    ctx.threads = 1;
  }

  // The block values apply_pass started from, and the decode of what it kept.
  void block_values(size_t face, std::vector<float> (&out)[3]) const {
    std::vector<uint8_t> present;
    (void)build_face_blocks(residual, cache, face, out, present);
  }
  Tensor<float> decode(const container::CoefficientBlock& b) const {
    const container::IndexLayout layout = container::make_index_layout(transform.axes).value();
    Tensor<float> c(transform.padded);
    const size_t samples = c.size() / (transform.padded[0] * transform.padded[1]);
    for (size_t i = 0; i < b.indices.size(); ++i) {
      const container::UnpackedIndex u = container::unpack_index(layout, b.indices[i]);
      const float v = b.quantized.empty() ? b.values[i] : float(b.quantized[i]) * b.scale;
      c[(size_t(u.x) * transform.padded[1] + u.y) * samples + u.sample] = v;
    }
    return inverse_block(transform, c).value();
  }
};

}  // namespace wtex::encoder
