#include "encoder/core/coefficient_passes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "common/core/parallel.h"

namespace wtex::encoder {

namespace {

// Runs body(face, blocks, present, coefficients) for every face in parallel
// chunks. Stops at the first error and returns it.
using FaceBody = std::function<Status(size_t face, std::vector<float> (&blocks)[3], const std::vector<uint8_t>& present,
                                      Tensor<float> (&coefficients)[3])>;

Status for_each_face(const PassContext& ctx, const FaceBody& body) {
  const size_t faces = ctx.cache->faces.size();
  WTEX_TRY(wtex::parallel_for_status(
      faces,
      [&](size_t begin, size_t end) -> Status {
        std::vector<float> blocks[3];
        std::vector<uint8_t> present;
        Tensor<float> coeffs[3];
        for (size_t f = begin; f < end; ++f) {
          build_face_blocks(*ctx.residual, f, ctx.cache->faces[f], blocks, present);
          for (int c = 0; c < 3; ++c) {
            auto r = forward_block(*ctx.transform, blocks[c]);
            if (!r.ok()) return r.error();
            coeffs[c] = std::move(r.value());
          }
          WTEX_TRY(body(f, blocks, present, coeffs));
        }
        return ok_status();
      },
      ctx.threads));
  if (ctx.progress) ctx.progress(faces, faces);
  return ok_status();
}

}  // namespace

Result<wavelet::MagnitudeHistogram> histogram_pass(const PassContext& ctx) {
  wavelet::MagnitudeHistogram total;
  std::vector<wavelet::MagnitudeHistogram> per_face(ctx.cache->faces.size());
  Status st = for_each_face(ctx, [&](size_t f, std::vector<float>(&)[3], const std::vector<uint8_t>&,
                                     Tensor<float>(&coeffs)[3]) -> Status {
    wavelet::MagnitudeHistogram h;
    for (auto& c : coeffs) WTEX_TRY(h.add(std::span<const float>(c.data(), c.size())));
    per_face[f] = std::move(h);
    return ok_status();
  });
  if (!st.ok()) return st.error();
  // Merge in face order so the sums do not depend on thread scheduling.
  for (const auto& h : per_face) total.merge(h);
  return total;
}

Result<std::vector<double>> collect_bin_pass(const PassContext& ctx, int bin) {
  std::vector<std::vector<double>> per_face(ctx.cache->faces.size());
  Status st = for_each_face(ctx, [&](size_t f, std::vector<float>(&)[3], const std::vector<uint8_t>&,
                                     Tensor<float>(&coeffs)[3]) -> Status {
    for (auto& c : coeffs) wavelet::collect_bin(std::span<const float>(c.data(), c.size()), bin, per_face[f]);
    return ok_status();
  });
  if (!st.ok()) return st.error();
  std::vector<double> all;
  for (auto& v : per_face) all.insert(all.end(), v.begin(), v.end());
  return all;
}

Result<ApplyResult> apply_pass(const PassContext& ctx, double threshold, Quantization q, double step) {
  if (q == Quantization::Compact && !(step > 0 && std::isfinite(step)))
    return make_error(ErrorCode::InvalidArgument, "compact quantization needs a positive step");
  const size_t faces = ctx.cache->faces.size();
  auto layout_result = container::make_index_layout(ctx.transform->axes);
  if (!layout_result.ok()) return layout_result.error();
  const container::IndexLayout layout = layout_result.value();
  const Shape& padded = ctx.transform->padded;
  const size_t sample_elems = element_count(padded) / (padded[0] * padded[1]);  // padded[0,1] = m > 0

  ApplyResult out;
  out.blocks.resize(faces * 3);
  std::vector<wavelet::SelectionStats> stats(faces);
  std::vector<double> err(faces, 0.0), energy(faces, 0.0);
  std::vector<uint64_t> values(faces, 0);

  Status st = for_each_face(ctx, [&](size_t f, std::vector<float>(&blocks)[3], const std::vector<uint8_t>& present,
                                     Tensor<float>(&coeffs)[3]) -> Status {
    for (uint32_t c = 0; c < 3; ++c) {
      Tensor<float>& t = coeffs[c];
      stats[f].merge(wavelet::apply_threshold(std::span<float>(t.data(), t.size()), threshold));
      container::CoefficientBlock& b = out.blocks[f * 3 + c];
      b.face = static_cast<uint32_t>(f);
      b.channel = c;
      float max_abs = 0;
      for (size_t i = 0; i < t.size(); ++i) max_abs = std::max(max_abs, std::fabs(t[i]));
      if (q == Quantization::Int32) {
        // Integers up to 2^30 leave headroom below INT32_MAX; an all-zero block keeps scale 1.
        // Floored at FLT_MIN (docs/stability.md): for a block whose peak is
        // below 2^30·FLT_MIN ≈ 1.3e-29 the scale would be subnormal (imprecise
        // enough that |q| passes 2^30) or 0 (a division by zero, and a scale
        // the reader rejects). The floor keeps |q| <= 2^30.
        b.scale = max_abs > 0 ? std::max(max_abs / static_cast<float>(1 << 30), std::numeric_limits<float>::min()) : 1.0f;
      } else if (q == Quantization::Compact) {
        // One step for every block: the reader stores it per block anyway,
        // and zstd codes the repeated float almost for free. Never below
        // the Int32 resolution, so the integers stay below 2^30.
        b.scale = std::max({static_cast<float>(step), max_abs / static_cast<float>(1 << 30),
                            std::numeric_limits<float>::min()});  // FLT_MIN: as for Int32 above
      }
      for (size_t i = 0; i < t.size(); ++i) {
        if (t[i] == 0.0f) continue;
        if (q == Quantization::Compact && std::lround(t[i] / b.scale) == 0) {  // scale > 0 above
          t[i] = 0.0f;  // rounds to nothing: storing it would cost bytes for no change
          continue;
        }
        // Flat index over (x, y, samples…) in the padded shape.
        const size_t x = i / (padded[1] * sample_elems);
        const size_t y = (i / sample_elems) % padded[1];
        const size_t s = i % sample_elems;
        b.indices.push_back(container::pack_index(layout, static_cast<uint32_t>(x), static_cast<uint32_t>(y),
                                                  static_cast<uint32_t>(s)));
        if (q != Quantization::Float32) {
          const int32_t qv = static_cast<int32_t>(std::lround(t[i] / b.scale));  // scale > 0 when any c != 0
          b.quantized.push_back(qv);
          t[i] = static_cast<float>(qv) * b.scale;  // what the decoder will see
        } else {
          b.values.push_back(t[i]);
        }
      }
      auto rec = inverse_block(*ctx.transform, t);
      if (!rec.ok()) return rec.error();
      const Tensor<float>& r = rec.value();
      for (size_t i = 0; i < present.size(); ++i) {
        if (!present[i]) continue;
        const double d = static_cast<double>(r[i]) - blocks[c][i];
        err[f] += d * d;
        energy[f] += static_cast<double>(blocks[c][i]) * blocks[c][i];
        ++values[f];
      }
    }
    return ok_status();
  });
  if (!st.ok()) return st.error();
  for (size_t f = 0; f < faces; ++f) {
    out.stats.merge(stats[f]);
    out.valid_squared_error += err[f];
    out.valid_energy += energy[f];
    out.valid_values += values[f];
  }
  return out;
}

}  // namespace wtex::encoder
