// The component stream of the eigen-texture section (docs/container.md
// §2.8): per face, k eigen-vectors, each a basis over the face's used texels
// (values_per_view = m(m+1)/2 texels × 3 channels) and one coefficient per
// view, all quantized to integers.
//
// Reconstruction of face f, view g, value j (texel t = j / 3, channel j % 3):
//   X[g][j] = mean[j] + Σ_k (coef_k[g] · step) · (basis_k[j] · basis_step_k)
//   basis_step_k = 2^(−scale_code_k / 16) ≈ step / s_k
// The scale code is the component's singular value s_k over `step`, in
// steps of 2^(1/16). The coefficients carry s_k and the basis is unit-norm,
// so a coefficient (step) and a basis value (step / s_k, times the
// coefficients' norm s_k) each add about step²/12 of squared error.
//
// Stream (zigzag LEB128 varints, docs/container.md): the k of every face,
// then the scale codes of every component (face order, then component
// order), then all coefficients (component by component, view order), then
// all basis values (component by component, value order).
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/core/result.h"

namespace wtex::baselines {

struct EigenComponent {
  int32_t scale_code = 0;
  std::vector<int32_t> coefficients;  // one per view
  std::vector<int32_t> basis;         // values_per_view
};

using EigenFace = std::vector<EigenComponent>;

inline float eigen_basis_step(int32_t scale_code) { return std::exp2(-static_cast<float>(scale_code) / 16.0f); }

// The used texels of an m×m patch in stream order: rows y = 0..m−1, then
// columns x = 0..m−1−y (the triangle's half, x + y ≤ m − 1).
// The texels a patch stores, entries y·m + x: the triangle's half (x + y < m),
// or every texel of a square patch (a texel session's, kFaceSquarePatch).
std::vector<uint32_t> used_texel_order(uint32_t m, bool square = false);

// The raw (pre-zstd) stream. InvalidArgument when a component's arrays do
// not have `views` and `values` entries.
Result<std::vector<uint8_t>> pack_eigen_stream(const std::vector<EigenFace>& faces, uint32_t views, uint32_t values);

// The inverse, with every count checked against what the stream can hold:
// InvalidData (naming `where`) for a stream that ends early, has bytes left
// over, holds another component total than `component_count`, or a value
// outside 32 bits.
Result<std::vector<EigenFace>> unpack_eigen_stream(std::span<const uint8_t> raw, uint32_t faces, uint32_t views,
                                                   uint32_t values, uint32_t component_count, const std::string& where);

}  // namespace wtex::baselines
