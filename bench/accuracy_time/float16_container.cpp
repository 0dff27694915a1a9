#include "bench/accuracy_time/float16_container.h"

#include <algorithm>
#include <cmath>

#include "common/container/container_reader.h"
#include "common/container/container_writer.h"

namespace wtex::bench {

float round_to_float16(float v, bool* clamped) {
  if (std::isnan(v)) return v;
  constexpr float kMaxHalf = 65504.f;
  // IEEE rounding sends |v| >= 65520 (half-way to 2^16) to Inf: clamp those.
  constexpr float kOverflow = 65520.f;
  if (std::fabs(v) >= kOverflow) {
    if (clamped) *clamped = true;
    return std::copysign(kMaxHalf, v);
  }
  // binary16 keeps 11 significant bits for normals (exponent >= -14) and a
  // fixed spacing of 2^-24 below 2^-14 (subnormals). Rounding to a multiple
  // of that spacing with nearbyint (round half to even in the default mode)
  // is exact in float: the scaled value has at most 24 significant bits.
  int exponent = 0;
  std::frexp(v, &exponent);  // v = f * 2^exponent, 0.5 <= |f| < 1 (v != 0)
  if (v == 0.f) return v;
  const int spacing_exp = std::max(exponent - 11, -24);
  const float scaled = std::ldexp(v, -spacing_exp);
  return std::ldexp(std::nearbyint(scaled), spacing_exp);  // |v| < 65520: at most 65504
}

Result<Float16CopyStats> write_float16_copy(const std::filesystem::path& input, const std::filesystem::path& output) {
  auto c = container::read_container(input);
  if (!c) return c.error();
  const container::ContainerView& v = c->view();
  if (!v.coefficients)
    return make_error(ErrorCode::InvalidArgument, input.string() + ": no coefficients section to round to float16");
  const container::CoefficientsView& cv = *v.coefficients;

  container::ContainerContents out;
  out.metadata = v.metadata;
  out.mesh = v.mesh;
  out.atlas = v.atlas;
  out.diffuse = v.diffuse;
  out.specular = v.specular;
  container::CoefficientSet set;
  set.encoding = container::EntryEncoding::Float32;
  set.channels = cv.channels();
  set.decomposition = cv.decomposition();  // the layout the positions refer to
  set.axes = cv.axes();
  set.blocks.reserve(cv.block_count());
  Float16CopyStats stats;
  for (size_t b = 0; b < cv.block_count(); ++b) {
    const container::BlockInfo info = cv.block(b);
    container::CoefficientBlock block;
    block.face = info.face;
    block.channel = info.channel;
    block.scale = 1.f;  // values are stored dequantized
    block.indices.reserve(info.entry_count);
    block.values.reserve(info.entry_count);
    for (uint64_t i = info.first_entry; i < info.first_entry + info.entry_count; ++i) {
      const float exact = cv.entry_value(info, i);
      bool clamped = false;
      const float h = round_to_float16(exact, &clamped);
      stats.coefficients++;
      stats.clamped += clamped;
      stats.flushed_zero += exact != 0.f && h == 0.f;
      stats.max_abs_error = std::max(stats.max_abs_error, std::fabs(double(exact) - double(h)));
      block.indices.push_back(cv.entry_index(i));
      block.values.push_back(h);
    }
    set.blocks.push_back(std::move(block));
  }
  out.coefficients = std::move(set);
  auto st = container::write_container(output, out);
  if (!st) return make_error(st.error().code(), output.string() + ": " + st.error().detail());
  return stats;
}

}  // namespace wtex::bench
