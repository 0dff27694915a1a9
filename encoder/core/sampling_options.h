// Which texel samples an image session yields (texel_sampler.h) and how the
// images are reduced before sampling (holdout.h).
#pragma once

#include <cstdint>
#include <vector>

#include "encoder/core/holdout.h"
#include "encoder/core/texel_density.h"

namespace wtex::encoder {

// Where an image session's valid samples are kept between the passes
// (disk_sample_store.h): auto picks the disk when the cache could exceed
// kSampleMemoryLimit.
enum class SampleStorage { Auto, Memory, Disk };

// How the patch sides are chosen: one side m for every face (`-m`), or per
// face from the pixels it covers in its best view (`--texel-density auto`,
// texel_density.h).
enum class TexelDensity { Fixed, Auto };

// The largest sample cache `auto` keeps in memory, bounded from above by
// texels · grid points · sizeof(CachedSample) (every texel seen from every
// grid point): fish at -m 16 (1.4 GB bound, 0.25 GB real) stays in memory.
constexpr uint64_t kSampleMemoryLimit = uint64_t{2} << 30;

struct SamplingOptions {
  int patch_size = 16;             // m: texels per patch side (TexelDensity::Fixed)
  TexelDensity texel_density = TexelDensity::Fixed;
  double texels_per_pixel = kDefaultTexelsPerPixel;  // TexelDensity::Auto (texel_density.h)
  // When set, each face's side as given (wtex-eval: the container's atlas),
  // whatever patch_size and texel_density say.
  std::vector<uint32_t> patch_sides;
  bool shadow_test = true;         // trace cast-shadow rays (the fits leave shadowed samples out)
  float min_cos_view = 0.15f;      // samples seen more grazingly are not measured (texel_sampler.h)
  float depth_tolerance_px = 2.0f; // footprint depth test (texel_sampler.h)
  // Encode-side hold-out: sample only the kept images (holdout.h). The
  // evaluator samples the full session and interpolates instead.
  HoldoutSpec holdout;
  SampleStorage sample_store = SampleStorage::Auto;
};

}  // namespace wtex::encoder
