// Settings of one encode, grouped by the stage that reads them
// (docs/encoder.md, "Pipeline"); wtex-encode's flags map onto them one to one.
#pragma once

#include <cstddef>
#include <string>

#include "common/core/result.h"
#include "common/wavelet/filters.h"
#include "common/wavelet/transform_spec.h"
#include "encoder/core/reflection_model.h"
#include "encoder/core/sampling_options.h"

namespace wtex::encoder {

// The methods wtex-encode knows (encoder/methods/make_method.cpp builds each).
enum class MethodId {
  WaveletTexture,  // model + wavelet-compressed residual (the paper's method)
  ModelOnly,       // model, no residual (paper §3.2)
  ImageBased,      // the same n-D wavelet on the raw texel tensor, no model (paper §3.3)
  EigenTexture,    // baseline: per-triangle PCA of the raw texels (Nishino et al.)
  Jpeg2000,        // baseline: each view's texel atlas through OpenJPEG
};
// "wavelet-texture", "model-only", "image-based", "eigen-texture", "jpeg2000"
const char* method_name(MethodId m);
Result<MethodId> parse_method(const std::string& name);

enum class Storage {
  Paper,    // 1-byte albedo, 1-byte K_s, 4-byte σ, 4-byte integer coefficients (paper §3.3)
  Compact,  // see docs/container.md "compact storage"
};
const char* storage_name(Storage s);
Result<Storage> parse_storage(const std::string& name);

// auto | memory | disk (sampling_options.h).
Result<SampleStorage> parse_sample_storage(const std::string& name);
Result<TexelDensity> parse_texel_density(const std::string& name);
const char* texel_density_name(TexelDensity d);

struct Budget {
  enum class Kind { Ratio, Coefficients, Psnr };
  Kind kind = Kind::Ratio;
  double value = 20.0;  // ratio R, coefficient count, or PSNR in dB
};

// Compact albedo step used when no byte split chooses one: 1/255, the paper's
// 1-byte resolution, before the lossless tail is dropped by quantization.
inline constexpr float kDefaultAlbedoStep = 1.0f / 255.0f;

// Stage "fit": the per-texel Lambert albedo and the global lobe.
struct FitOptions {
  SpecularModel specular = SpecularModel::TorranceSparrowSimple;
  float fresnel_ior = 1.5f;              // eq. 9 only
  int iterations = 50;                   // Levenberg–Marquardt iterations of the lobe fit
  float min_cos_incidence = 0.1f;        // the diffuse fit ignores samples lit more grazingly
  size_t specular_samples = 200000;      // deterministic subsample of the lobe fit
};

// Stage "residual+transform": the block transform (docs/wavelet.md).
struct TransformOptions {
  wavelet::Wavelet wavelet = wavelet::Wavelet::Db2;
  int levels = 3;                                     // per transformed axis, capped by what each axis allows
  wavelet::Padding padding = wavelet::Padding::Zero;  // non-periodic sampling axes
  // How the block transform combines (x, y) with the sampling axes: separable
  // lets the runtime decode a view as "contract the sampling axes, then one
  // 2-D inverse per patch".
  wavelet::Decomposition decomposition = wavelet::Decomposition::Separable;
};

// Stages "code parameters" and "select": how the budget is met.
struct BudgetSearchOptions {
  double psnr_tolerance_db = 0.3;  // --psnr D yields PSNR in [D, D + tolerance]
  double size_tolerance = 0.03;    // --ratio: container bytes within this share of raw / R
  // Compact storage: albedo quantization step (albedo units; 0 = chosen by
  // the byte split for --ratio, kDefaultAlbedoStep otherwise), and the
  // residual quantization step as a multiple of the selection threshold:
  // 1.5 reconstructs the smallest kept magnitudes (the threshold t up to
  // 2.25 t) at 1.5 t, inside their range instead of at its edge, and its
  // larger step costs fewer bits per value (docs/results.md, "Quantization
  // step": +0.3 dB on fish at 20:1 against 1.0 at matched bytes).
  float albedo_step = 0.0f;
  double compact_step_factor = 1.5;
  // Compact storage: the coefficients' entropy coder. Context (entry
  // encoding 3) is the default; zstd (entry encoding 2, the earlier one) is
  // kept for comparisons at matched bytes (docs/results.md,
  // "Context-coded coefficients").
  bool zstd_coefficients = false;
};

struct EncodeOptions {
  MethodId method = MethodId::WaveletTexture;
  Storage storage = Storage::Compact;
  Budget budget;
  SamplingOptions sampling;
  FitOptions fit;
  TransformOptions transform;
  BudgetSearchOptions search;
  int threads = 0;  // 0: all cores
};

}  // namespace wtex::encoder
