// Settings of one encode (wtex-encode's flags map onto these one to one).
#pragma once

#include <string>

#include "common/core/result.h"
#include "common/wavelet/filters.h"
#include "common/wavelet/transform_spec.h"
#include "encoder/core/holdout.h"
#include "encoder/core/reflection_model.h"

namespace wtex::encoder {

enum class Method {
  WaveletTexture,  // model + wavelet-compressed residual (the paper's method)
  ModelOnly,       // model, no residual (paper §3.2)
  ImageBased,      // the same n-D wavelet on the raw texel tensor, no model (paper §3.3)
  EigenTexture,    // baseline: per-triangle PCA of the raw texels (Nishino et al.), encoder/baselines
  Jpeg2000,        // baseline: each view's texel atlas through OpenJPEG, encoder/baselines
};
// "wavelet-texture", "model-only", "image-based", "eigen-texture", "jpeg2000"
const char* method_name(Method m);
// The baselines code the raw texels with no reflection model and their own
// sections (docs/container.md §2.8-2.9).
inline bool is_baseline_method(Method m) { return m == Method::EigenTexture || m == Method::Jpeg2000; }
Result<Method> parse_method(const std::string& name);

enum class Storage {
  Paper,    // 1-byte albedo, 1-byte K_s, 4-byte σ, 4-byte integer coefficients (paper §3.3)
  Compact,  // see docs/container.md "compact storage"
};
const char* storage_name(Storage s);
Result<Storage> parse_storage(const std::string& name);

struct Budget {
  enum class Kind { Ratio, Coefficients, Psnr };
  Kind kind = Kind::Ratio;
  double value = 20.0;  // ratio R, coefficient count, or PSNR in dB
};

// Compact albedo step used when no byte split chooses one: 1/255, the paper's
// 1-byte resolution, before the lossless tail is dropped by quantization.
inline constexpr float kDefaultAlbedoStep = 1.0f / 255.0f;

struct EncodeOptions {
  Method method = Method::WaveletTexture;
  Storage storage = Storage::Compact;
  Budget budget;
  int patch_size = 16;                 // m
  wavelet::Wavelet wavelet = wavelet::Wavelet::Db2;
  int levels = 3;                      // per transformed axis, capped by what each axis allows
  wavelet::Padding padding = wavelet::Padding::Zero;  // non-periodic sampling axes
  // How the block transform combines (x, y) with the sampling axes
  // (docs/wavelet.md): separable lets the runtime decode a view as "contract
  // the sampling axes, then one 2-D inverse per patch".
  wavelet::Decomposition decomposition = wavelet::Decomposition::Separable;
  SpecularModel specular = SpecularModel::TorranceSparrowSimple;
  float fresnel_ior = 1.5f;            // eq. 9 only
  int fit_iterations = 50;
  float min_cos_incidence = 0.1f;      // diffuse fit ignores samples lit more grazingly
  float min_cos_view = 0.15f;          // samples seen more grazingly are not measured (texel_sampler.h)
  float depth_tolerance_px = 2.0f;     // footprint depth test (texel_sampler.h)
  size_t specular_fit_samples = 200000;  // subsample of the lobe fit (deterministic)
  bool shadow_test = true;             // leave cast-shadowed samples out of the fits
  double psnr_tolerance_db = 0.3;      // --psnr D yields PSNR in [D, D + tolerance]
  // Compact storage: albedo quantization step (albedo units, 0 = chosen by the
  // byte split for --ratio, kDefaultAlbedoStep otherwise), and the residual
  // quantization step as a multiple of the selection threshold.
  float albedo_step = 0.0f;
  double compact_step_factor = 1.0;
  double size_tolerance = 0.03;        // --ratio: container bytes within this share of raw / R
  int threads = 0;                     // 0: all cores
  HoldoutSpec holdout;                 // --holdout every=K: encode every K-th axis-0 sample only
};

}  // namespace wtex::encoder
