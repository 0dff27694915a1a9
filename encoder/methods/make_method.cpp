#include "encoder/methods/make_method.h"

#include <cmath>

#include "encoder/methods/eigen_texture_method.h"
#include "encoder/methods/image_based_method.h"
#include "encoder/methods/jpeg2000_method.h"
#include "encoder/methods/model_only_method.h"
#include "encoder/methods/wavelet_texture_method.h"

namespace wtex::encoder {

namespace {

Status invalid(const std::string& message) { return make_error(ErrorCode::InvalidArgument, message); }

// The budget values no method can meet.
Status check_budget(const Budget& b) {
  if (b.kind == Budget::Kind::Ratio && !(b.value > 0 && std::isfinite(b.value)))
    return invalid("--ratio must be positive");
  if (b.kind == Budget::Kind::Psnr && !(b.value > 0 && b.value < 200))
    return invalid("--psnr must be between 0 and 200 dB");
  if (b.kind == Budget::Kind::Coefficients && !(b.value >= 0 && b.value <= 1e18))
    return invalid("--coefficients must be a count >= 0");
  return ok_status();
}

// The settings every method reads the same way.
Status check_common(const EncodeOptions& o) {
  if (o.sampling.patch_size < 2 || o.sampling.patch_size > 256)
    return invalid("--patch-size must be between 2 and 256 texels");
  if (o.transform.levels < 0 || o.transform.levels > 16) return invalid("--levels must be between 0 and 16");
  if (!(o.search.albedo_step >= 0 && o.search.albedo_step <= 1)) return invalid("--albedo-step must be in [0, 1]");
  if (!(o.search.size_tolerance > 0 && o.search.size_tolerance < 1))
    return invalid("--size-tolerance must be in (0, 1)");
  if (!(o.search.psnr_tolerance_db > 0 && o.search.psnr_tolerance_db < 100))
    return invalid("--psnr-tolerance must be in (0, 100) dB");
  if (!(o.search.compact_step_factor > 0 && o.search.compact_step_factor <= 2))
    return invalid("--compact-step must be in (0, 2]");
  if (o.fit.iterations < 0) return invalid("--fit-iterations must be >= 0");
  // Their sections store one patch side (docs/container.md §2.3.1).
  if (o.sampling.texel_density == TexelDensity::Auto &&
      (o.method == MethodId::EigenTexture || o.method == MethodId::Jpeg2000))
    return invalid(std::string("--texel-density auto: the ") + method_name(o.method) +
                   " baseline codes atlases of one patch side (use -m)");
  if (o.threads < 0) return invalid("--threads must be >= 0 (0: all cores)");
  return ok_status();
}

}  // namespace

Status validate(const EncodeOptions& o) {
  WTEX_TRY(check_budget(o.budget));
  WTEX_TRY(check_common(o));
  switch (o.method) {
    case MethodId::WaveletTexture: return WaveletTextureMethod::check(o);
    case MethodId::ModelOnly: return ModelOnlyMethod::check(o);
    case MethodId::ImageBased: return ImageBasedMethod::check(o);
    case MethodId::EigenTexture: return EigenTextureMethod::check(o);
    case MethodId::Jpeg2000: return Jpeg2000Method::check(o);
  }
  return invalid("unknown method");
}

std::unique_ptr<Method> make_method(const EncodeOptions& o) {
  switch (o.method) {
    case MethodId::WaveletTexture: return WaveletTextureMethod::create(o);
    case MethodId::ModelOnly: return ModelOnlyMethod::create(o);
    case MethodId::ImageBased: return ImageBasedMethod::create(o);
    case MethodId::EigenTexture: return EigenTextureMethod::create(o);
    case MethodId::Jpeg2000: return Jpeg2000Method::create(o);
  }
  return nullptr;
}

}  // namespace wtex::encoder
