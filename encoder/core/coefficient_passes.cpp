#include "encoder/core/coefficient_passes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "common/container/coefficients_section.h"

#include "common/core/parallel.h"
#include "common/core/progress_bar.h"
#include "encoder/core/pass_gathering.h"
#include "encoder/core/texel_coefficients.h"

namespace wtex::encoder {

namespace {

// Runs body(face, channel, block, present, coefficients) for every face and
// colour channel, channels in order within a face. Faces run in parallel
// chunks; a store that streams its samples from a file (a texel session's
// one big face) builds one channel per visit and gives the transform all
// threads instead. Stops at the first error and returns it.
using ChannelBody = std::function<Status(size_t face, uint32_t channel, const std::vector<float>& block,
                                         const std::vector<uint8_t>& present, Tensor<float>& coefficients)>;

// A body that does not read the block's values lets the transform take the
// block's memory (no copy of a texel session's hundreds of MB).
Status transform_channel(const PassContext& ctx, size_t f, uint32_t c, std::vector<float>& block,
                         const std::vector<uint8_t>& present, int threads, bool body_reads_block,
                         const ChannelBody& body) {
  const BlockTransform& t = ctx.transforms->for_face(f);
  auto r = body_reads_block ? forward_block(t, block, threads) : forward_block(t, std::move(block), threads);
  if (!r.ok()) return r.error();
  return body(f, c, block, present, r.value());
}

// The faces [first, last) of the pass; `progress` counts them as they finish.
Status for_each_channel_block(const PassContext& ctx, const ChannelBody& body, bool body_reads_block, size_t first,
                              size_t last, ProgressCounter& progress) {
  const SampleStore& samples = *ctx.samples;
  if (ctx.direct) {
    const std::vector<float> no_block;  // the body learns from the empty mask that there is none
    const std::vector<uint8_t> no_mask;
    if (first > 0 || last == 0) return ok_status();  // its one face is face 0
    for (uint32_t c = 0; c < 3; ++c) {
      auto t = ctx.direct->coefficients(c, *ctx.residual);
      if (!t.ok()) return t.error();
      WTEX_TRY(body(0, c, no_block, no_mask, t.value()));
    }
  } else if (samples.streams()) {
    std::vector<float> blocks[3];
    std::vector<uint8_t> present;
    for (size_t f = first; f < last; ++f)
      for (uint32_t c = 0; c < 3; ++c) {
        std::array<bool, 3> which{};
        which[c] = true;
        WTEX_TRY(build_face_blocks(*ctx.residual, samples, f, blocks, present, which));
        WTEX_TRY(transform_channel(ctx, f, c, blocks[c], present, ctx.threads, body_reads_block, body));
        blocks[c] = {};
        if (c == 2) progress.add();
      }
  } else {
    WTEX_TRY(wtex::parallel_for_status(
        last - first,
        [&](size_t begin, size_t end) -> Status {
          std::vector<float> blocks[3];
          std::vector<uint8_t> present;
          for (size_t f = first + begin; f < first + end; ++f) {
            WTEX_TRY(build_face_blocks(*ctx.residual, samples, f, blocks, present));
            for (uint32_t c = 0; c < 3; ++c)
              WTEX_TRY(transform_channel(ctx, f, c, blocks[c], present, 1, body_reads_block, body));
            progress.add();
          }
          return ok_status();
        },
        ctx.threads));
  }
  return ok_status();
}

// The faces this process passes over: its share, or every face.
FaceShare own_faces(const PassContext& ctx) {
  return ctx.cluster ? ctx.share : FaceShare{0, ctx.samples->face_count()};
}

// Every face of the pass (of this process's share).
Status for_each_channel_block(const PassContext& ctx, const ChannelBody& body, bool body_reads_block) {
  const FaceShare share = own_faces(ctx);
  ProgressCounter progress(share.count(), ctx.progress);
  WTEX_TRY(for_each_channel_block(ctx, body, body_reads_block, share.first, share.last, progress));
  progress.finish();
  return ok_status();
}

// Faces whose histograms are held at a time before they are merged.
constexpr size_t kHistogramChunkFaces = 1024;

// One face's histogram as its nonzero bins, in bin order. A dense histogram
// is 64 KB (4096 bins of count and energy) and a face fills a few hundred
// bins: building and zeroing a dense one per face cost more than the pass's
// transforms.
struct FaceBins {
  std::vector<uint16_t> bin;
  std::vector<uint64_t> count;
  std::vector<double> energy;

  FaceBins() = default;
  explicit FaceBins(const wavelet::MagnitudeHistogram& h) {
    for (int b = 0; b < wavelet::MagnitudeHistogram::kBins; ++b)
      if (h.count(b) > 0 || h.energy(b) != 0) {
        bin.push_back(static_cast<uint16_t>(b));
        count.push_back(h.count(b));
        energy.push_back(h.energy(b));
      }
  }
  // As merging the dense histogram: its zero bins add nothing.
  void merge_into(wavelet::MagnitudeHistogram& h) const {
    for (size_t i = 0; i < bin.size(); ++i) h.add_bin(bin[i], count[i], energy[i]);
  }
};

}  // namespace

Result<wavelet::MagnitudeHistogram> histogram_pass(const PassContext& ctx) {
  const FaceShare share = own_faces(ctx);
  // One histogram per group of kShareGroupFaces faces (shares start at group
  // boundaries), each the merge of its faces in face order; the total is the
  // merge of the groups in order. The same sums for any thread and process
  // count.
  const size_t first_group = share.first / kShareGroupFaces;
  std::vector<wavelet::MagnitudeHistogram> groups((share.count() + kShareGroupFaces - 1) / kShareGroupFaces);
  ProgressCounter progress(share.count(), ctx.progress);
  for (size_t first = share.first; first < share.last; first += kHistogramChunkFaces) {
    const size_t last = std::min(share.last, first + kHistogramChunkFaces);
    std::vector<FaceBins> per_face(last - first);
    WTEX_TRY(for_each_channel_block(ctx, [&](size_t f, uint32_t c, const std::vector<float>&, const std::vector<uint8_t>&,
                                             Tensor<float>& coeffs) -> Status {
      // A face's three channels come in order on one thread, into one
      // histogram: the sums of the dense per-face histogram this replaces.
      thread_local wavelet::MagnitudeHistogram face;
      if (c == 0) face.reset();
      WTEX_TRY(face.add(std::span<const float>(coeffs.data(), coeffs.size())));
      if (c == 2) per_face[f - first] = FaceBins(face);
      return ok_status();
    }, false, first, last, progress));
    for (size_t f = first; f < last; ++f) per_face[f - first].merge_into(groups[f / kShareGroupFaces - first_group]);
  }
  progress.finish();
  if (ctx.cluster) {
    auto all = gather_histograms(*ctx.cluster, groups);
    if (!all.ok()) return all.error();
    groups = std::move(all.value());
  }
  wavelet::MagnitudeHistogram total;
  for (const auto& g : groups) total.merge(g);
  return total;
}

Result<std::vector<double>> collect_bin_pass(const PassContext& ctx, int bin) {
  const FaceShare share = own_faces(ctx);
  std::vector<std::vector<double>> per_face(share.count());
  Status st = for_each_channel_block(ctx, [&](size_t f, uint32_t, const std::vector<float>&, const std::vector<uint8_t>&,
                                              Tensor<float>& coeffs) -> Status {
    wavelet::collect_bin(std::span<const float>(coeffs.data(), coeffs.size()), bin, per_face[f - share.first]);
    return ok_status();
  }, false);
  if (!st.ok()) return st.error();
  std::vector<double> all;
  for (auto& v : per_face) all.insert(all.end(), v.begin(), v.end());
  if (ctx.cluster) return allgather_values(*ctx.cluster, all, "bin magnitudes");
  return all;
}

namespace {

// The stored scale of a block's integers.
float block_scale(Quantization q, double step, float max_abs) {
  if (q == Quantization::Int32)
    // Integers up to 2^30 leave headroom below INT32_MAX; an all-zero block keeps scale 1.
    // Floored at FLT_MIN (docs/stability.md): for a block whose peak is
    // below 2^30·FLT_MIN ≈ 1.3e-29 the scale would be subnormal (imprecise
    // enough that |q| passes 2^30) or 0 (a division by zero, and a scale
    // the reader rejects). The floor keeps |q| <= 2^30.
    return max_abs > 0 ? std::max(max_abs / static_cast<float>(1 << 30), std::numeric_limits<float>::min()) : 1.0f;
  if (q == Quantization::Compact)
    // One step for every block: the reader stores it per block anyway,
    // and zstd codes the repeated float almost for free. Never below
    // the Int32 resolution, so the integers stay below 2^30.
    return std::max({static_cast<float>(step), max_abs / static_cast<float>(1 << 30),
                     std::numeric_limits<float>::min()});  // FLT_MIN: as for Int32 above
  return 1.0f;
}

// Turns the kept coefficients of `t` (at `kept`, ascending) into the block's
// entries, and leaves in `t` exactly what the decoder will see (quantized;
// entries that round to 0 dropped).
void store_entries(Tensor<float>& t, const std::vector<size_t>& kept, Quantization q, double step,
                   const container::IndexLayout& layout, const Shape& padded, container::CoefficientBlock& b) {
  const size_t sample_elems = element_count(padded) / (padded[0] * padded[1]);  // padded[0,1] = m > 0
  float max_abs = 0;  // over the kept ones: the others are zero
  for (size_t i : kept) max_abs = std::max(max_abs, std::fabs(t[i]));
  b.scale = block_scale(q, step, max_abs);
  // Sized once: grown by doubling, the entry vectors of millions of blocks
  // held up to twice their entries (GBs at a million faces).
  b.indices.reserve(kept.size());
  if (q == Quantization::Float32) b.values.reserve(kept.size());
  else b.quantized.reserve(kept.size());
  for (size_t i : kept) {
    const long rounded = q == Quantization::Float32 ? 1 : std::lround(t[i] / b.scale);  // scale > 0 (block_scale)
    if (q == Quantization::Compact && rounded == 0) {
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
      const int32_t qv = static_cast<int32_t>(rounded);
      b.quantized.push_back(qv);
      t[i] = static_cast<float>(qv) * b.scale;  // what the decoder will see
    } else {
      b.values.push_back(t[i]);
    }
  }
}

// Σ (r − x)² and Σ x² over the measured samples, each in four interleaved
// sums: a single running sum is a chain of dependent additions, which set
// the speed of this loop over every sample of every pass.
void add_measured_error(const Tensor<float>& r, const std::vector<float>& block, const std::vector<uint8_t>& present,
                        FaceErrors& fe) {
  double err[4] = {0, 0, 0, 0}, energy[4] = {0, 0, 0, 0};
  uint64_t values = 0;
  for (size_t i = 0; i < present.size(); ++i) {
    // A select, not a product: an unmeasured position's value is not read.
    const double d = present[i] ? static_cast<double>(r[i]) - block[i] : 0.0;
    const double x = present[i] ? static_cast<double>(block[i]) : 0.0;
    err[i & 3] += d * d;
    energy[i & 3] += x * x;
    values += present[i] ? 1 : 0;
  }
  fe.squared_error += (err[0] + err[1]) + (err[2] + err[3]);
  fe.energy += (energy[0] + energy[1]) + (energy[2] + energy[3]);
  fe.values += values;
}

}  // namespace

Result<ApplyResult> apply_pass(const PassContext& ctx, double threshold, Quantization q, double step) {
  if (q == Quantization::Compact && !(step > 0 && std::isfinite(step)))
    return make_error(ErrorCode::InvalidArgument, "compact quantization needs a positive step");
  const size_t faces = ctx.samples->face_count();
  // Every face's entries use the section's index layout (its largest side).
  auto layout = container::make_index_layout(ctx.transforms->section().axes);
  if (!layout.ok()) return layout.error();
  ApplyResult out;
  out.blocks.resize(faces * 3);
  std::vector<FaceErrors> per_face(faces);
  const FaceShare share = own_faces(ctx);
  Status st = for_each_channel_block(ctx, [&](size_t f, uint32_t c, const std::vector<float>& block,
                                              const std::vector<uint8_t>& present, Tensor<float>& t) -> Status {
    FaceErrors& fe = per_face[f];
    // Without a block (TexelCoefficients: every sample measured, nothing
    // padded) the transform is orthonormal on the samples: the error is the
    // coefficients' change, the energy theirs.
    const bool parseval = present.empty();
    const Tensor<float> original = parseval ? t : Tensor<float>();
    thread_local std::vector<size_t> kept;
    fe.stats.merge(wavelet::apply_threshold(std::span<float>(t.data(), t.size()), threshold, &kept));
    container::CoefficientBlock& b = out.blocks[f * 3 + c];
    b.face = static_cast<uint32_t>(f);
    b.channel = c;
    const BlockTransform& transform = ctx.transforms->for_face(f);
    store_entries(t, kept, q, step, layout.value(), transform.padded, b);
    if (parseval) {
      for (size_t i = 0; i < t.size(); ++i) {
        const double d = static_cast<double>(original[i]) - t[i];
        fe.squared_error += d * d;
        fe.energy += static_cast<double>(original[i]) * original[i];
      }
      fe.values += t.size();
      return ok_status();
    }
    // The exact error at the measured samples, after quantization.
    auto rec = inverse_block(transform, std::move(t), ctx.samples->streams() ? ctx.threads : 1);
    if (!rec.ok()) return rec.error();
    add_measured_error(rec.value(), block, present, fe);
    return ok_status();
  }, true);
  if (!st.ok()) return st.error();
  if (ctx.cluster) WTEX_TRY(gather_applied(*ctx.cluster, share, per_face, out.blocks));
  for (const FaceErrors& fe : per_face) {
    out.stats.merge(fe.stats);
    out.valid_squared_error += fe.squared_error;
    out.valid_energy += fe.energy;
    out.valid_values += fe.values;
  }
  return out;
}

}  // namespace wtex::encoder
