// TransformSpec: which axes of a tensor are transformed, how many levels
// each, which axes are periodic (never padded) and how the others are padded
// up to a multiple of 2^levels. Periodization needs every transformed length
// divisible by 2^levels on that axis.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "common/core/result.h"
#include "common/tensor/tensor.h"

namespace wtex::wavelet {

enum class Padding {
  Zero,    // the paper: append zeros
  Smooth,  // mirror the signal into the pad region, blending from the end's
           // mirror image to the start's, so the periodic wrap has no jump
};

Result<Padding> parse_padding(std::string_view name);  // "zero" | "smooth"
const char* padding_name(Padding p);

// How the levels of several transformed axes combine (docs/wavelet.md).
enum class Decomposition {
  // Non-standard n-D (pywt wavedecn): at each level every axis that still has
  // levels is split, and only the all-low corner goes on to the next level.
  Mallat,
  // Tensor product of independent transforms: a 2-D Mallat over axes 0 and 1
  // (a block's x and y), and a 1-D multilevel transform along each other
  // axis (the sampling axes). Its synthesis factors into "contract each
  // sampling axis with its 1-D synthesis row, then a 2-D inverse of the
  // patch": a point of the sampling grid decodes in O(entries)
  // (common/decode/point_decoder.h), which the runtime decode relies on.
  Separable,
};
Result<Decomposition> parse_decomposition(std::string_view name);  // "mallat" | "separable"
const char* decomposition_name(Decomposition d);

struct TransformSpec {
  Shape shape;                 // the original (unpadded) shape
  std::vector<int> levels;     // per axis; 0 = axis not transformed
  std::vector<bool> periodic;  // per axis; a periodic axis is never padded
  Padding padding = Padding::Zero;
  Decomposition decomposition = Decomposition::Mallat;
};

// The in-place passes a decomposition runs, as per-axis level lists for the
// n-D Mallat kernels: Mallat = {levels}; Separable = {levels of axes 0-1
// only, then the levels of each axis 2.. alone} (passes without levels left
// out). The separable passes act on disjoint axes, so they commute: forward
// and inverse may run them in any order.
std::vector<std::vector<int>> decomposition_passes(std::span<const int> levels, Decomposition d);

// Largest L with n divisible by 2^L (the levels a periodic axis allows):
// 36 -> 2, 64 -> 6, 9 -> 0. Returns 0 for n == 0.
int max_periodic_levels(size_t n);

// Builds a spec with `levels` on each listed axis (negative axes count from
// the end, as in numpy). Axes of length 1 are left untransformed. Axes in
// periodic_axes are never padded; when pad_others is false every axis is
// treated as periodic (the pywt-compatible strict mode).
Result<TransformSpec> make_spec(const Shape& shape, std::span<const int> axes, int levels, bool pad_others,
                                std::span<const int> periodic_axes = {}, Padding padding = Padding::Zero);

// Checks sizes, ranks and divisibility; messages name the axis.
Status validate_spec(const TransformSpec& spec);

// The shape the coefficients have: non-periodic transformed axes rounded up to
// a multiple of 2^levels. Call on a validated spec.
Shape padded_shape(const TransformSpec& spec);

// Checks that every axis of `shape` is divisible by 2^levels[axis] (what the
// in-place transforms require) and that rank and level counts agree.
Status check_transform_shape(const Shape& shape, std::span<const int> levels);

// "--axes 1,2,3" style lists.
Result<std::vector<int>> parse_int_list(const std::string& text, const std::string& what);

}  // namespace wtex::wavelet
