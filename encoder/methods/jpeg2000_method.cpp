#include "encoder/methods/jpeg2000_method.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <cstdio>

#include "common/baselines/jpeg2000_codec.h"
#include "common/core/parallel.h"
#include "encoder/methods/baseline_common.h"

namespace wtex::encoder {

namespace {

constexpr uint32_t kPrecision = 12;  // bits per sample: 16× finer than the 8-bit input

// Atlas slots without a face (the last row) copy the patch above them so
// they add no edge.
Result<ViewAtlases> build_view_atlases(const SampledSession& in, int threads) {
  const AtlasLayout& atlas = in.geometry.atlas;
  const size_t G = in.grid.size(), m = static_cast<size_t>(atlas.patch_size);
  ViewAtlases a;
  a.width = static_cast<uint32_t>(atlas.width());
  a.height = static_cast<uint32_t>(atlas.height());
  const size_t plane = static_cast<size_t>(a.width) * a.height;
  // Two passes over the faces (rebuilding a face's blocks is cheap): the
  // range first, then the samples, so no float copy of all views is held.
  std::vector<float> face_max(atlas.faces, 0.0f);
  WTEX_TRY(wtex::parallel_for_status(
      atlas.faces,
      [&](size_t b, size_t e) -> Status {
        std::vector<float> blocks[3];
        for (size_t f = b; f < e; ++f) {
          WTEX_TRY(baseline_face_input(in, f, blocks));
          for (const auto& blk : blocks)
            for (float v : blk) face_max[f] = std::max(face_max[f], v);
        }
        return ok_status();
      },
      threads));
  float top = 0;
  for (float v : face_max) top = std::max(top, v);
  // The scale keeps linear 1.0 (the 8-bit input's full scale) on the grid;
  // brighter highlights widen the range.
  a.scale = std::max(top, 1.0f) / static_cast<float>((1u << kPrecision) - 1);
  const float inv = 1.0f / a.scale;  // scale > 0: max(top, 1) > 0
  const float hi = static_cast<float>((1u << kPrecision) - 1);
  a.views.resize(G);
  for (baselines::J2kImage& img : a.views) {
    img.width = a.width;
    img.height = a.height;
    img.precision = kPrecision;
    img.samples.assign(3 * plane, 0);
  }
  WTEX_TRY(wtex::parallel_for_status(
      atlas.faces,
      [&](size_t b, size_t e) -> Status {
        std::vector<float> blocks[3];
        for (size_t f = b; f < e; ++f) {
          WTEX_TRY(baseline_face_input(in, f, blocks));
          const glm::ivec2 o = atlas.patch_origin(f);
          for (int c = 0; c < 3; ++c)
            for (size_t x = 0; x < m; ++x)
              for (size_t y = 0; y < m; ++y)
                for (size_t g = 0; g < G; ++g) {
                  const float v = std::clamp(blocks[c][(x * m + y) * G + g] * inv, 0.0f, hi);
                  a.views[g].samples[c * plane + (o.y + y) * a.width + o.x + x] = static_cast<uint16_t>(std::lround(v));
                }
        }
        return ok_status();
      },
      threads));
  // Atlas slots without a face copy the patch above them.
  const size_t slots = static_cast<size_t>(atlas.columns) * atlas.rows;
  for (baselines::J2kImage& img : a.views)
    for (size_t s = atlas.faces; s < slots; ++s) {
      const glm::ivec2 o = atlas.patch_origin(s);
      if (static_cast<size_t>(o.y) < m) continue;  // a single row: nothing above
      for (int c = 0; c < 3; ++c)
        for (size_t y = 0; y < m; ++y)
          std::copy_n(img.samples.begin() + static_cast<std::ptrdiff_t>(c * plane + (o.y - m + y) * a.width + o.x), m,
                      img.samples.begin() + static_cast<std::ptrdiff_t>(c * plane + (o.y + y) * a.width + o.x));
    }
  return a;
}

}  // namespace

Status Jpeg2000Method::check(const EncodeOptions& o) {
  WTEX_TRY(check_baseline_storage(o));
  if (o.budget.kind != Budget::Kind::Ratio)
    return make_error(ErrorCode::InvalidArgument, "jpeg2000 takes its budget as --ratio (OpenJPEG's rate control); "
                                                  "--psnr and --coefficients are not supported for it");
  return ok_status();
}

std::unique_ptr<Method> Jpeg2000Method::create(const EncodeOptions& options) {
  return std::unique_ptr<Method>(new Jpeg2000Method(options));
}

Result<FittedModel> Jpeg2000Method::fit(const StageContext& ctx) { return empty_model(ctx.session); }

Result<ContainerParts> Jpeg2000Method::code_parameters(const StageContext& ctx, const FittedModel&) {
  StageClock clock(ctx.report, "view atlases");
  ContainerParts parts;
  if (ctx.session.session.kind == SessionKind::Texel)
    return make_error(ErrorCode::Unsupported, ctx.session.session.dir.string() +
                                                  ": jpeg2000 codes one image atlas per view of an object; a texel "
                                                  "session has no atlas of faces to code (use image-based or "
                                                  "eigen-texture as its baselines)");
  WTEX_TRY(baseline_base_parts(ctx.session, options_, parts));
  auto atlases = build_view_atlases(ctx.session, options_.threads);
  if (!atlases.ok()) return atlases.error();
  atlases_ = std::move(atlases.value());
  parts.contents.jpeg2000 = container::Jpeg2000Params{};
  container::Jpeg2000Params& j = *parts.contents.jpeg2000;
  j.width = atlases_.width;
  j.height = atlases_.height;
  j.channels = 3;
  j.precision = kPrecision;
  j.scale = atlases_.scale;
  return parts;
}

Result<std::vector<std::vector<uint8_t>>> Jpeg2000Method::encode_views(uint64_t cap) const {
  std::vector<std::vector<uint8_t>> streams(atlases_.views.size());
  Status st = wtex::parallel_for_status(
      streams.size(),
      [&](size_t b, size_t e) -> Status {
        for (size_t g = b; g < e; ++g) {
          baselines::J2kEncodeOptions jo;
          jo.max_bytes = cap;
          auto cs = baselines::encode_j2k(atlases_.views[g], jo);
          if (!cs.ok()) return cs.error();
          streams[g] = std::move(cs.value());
        }
        return ok_status();
      },
      options_.threads);
  if (!st.ok()) return st.error();
  return streams;
}

Result<BuiltContainer> Jpeg2000Method::search_rate(const StageContext& ctx, ContainerParts& parts) {
  StageClock clock(ctx.report, "openjpeg rate search");
  const double target = static_cast<double>(ctx.report.raw_bytes) / options_.budget.value;
  const double tolerance = options_.search.size_tolerance;
  container::Jpeg2000Params& j = *parts.contents.jpeg2000;
  const size_t G = atlases_.views.size();
  // Bytes outside the codestreams: the file with one-byte placeholders.
  j.codestreams.assign(G, std::vector<uint8_t>(1, 0));
  auto empty = build_baseline_file(parts);
  if (!empty.ok()) return empty.error();
  const double fixed = static_cast<double>(empty->container_bytes()) - static_cast<double>(G);
  if (fixed >= target)
    return impossible_budget(options_, target, "but the mesh-free sections around the codestreams alone take " +
                                                   std::to_string(static_cast<uint64_t>(fixed)) + " bytes");
  // Equal share per view, corrected by the measured total. OpenJPEG's cap
  // holds each codestream at or below its share; headers and the rate
  // allocation's granularity make it land a little below.
  double per_view = (target - fixed) / static_cast<double>(G);
  std::optional<BuiltContainer> best;
  double best_miss = 1e300;
  for (int it = 0; it < 8; ++it) {
    ++ctx.report.budget_iterations;
    const uint64_t cap = static_cast<uint64_t>(std::max(1.0, std::floor(per_view)));
    auto streams = encode_views(cap);
    if (!streams.ok()) return streams.error();
    j.codestreams = std::move(streams.value());
    auto file = build_baseline_file(parts);
    if (!file.ok()) return file.error();
    const double bytes = static_cast<double>(file->container_bytes());
    const double miss = bytes / target - 1.0;  // target > 0: raw_bytes > 0, ratio > 0
    if (ctx.observer.trace) {
      char line[160];
      std::snprintf(line, sizeof line, "jpeg2000 size search %d: cap %llu bytes/view, container %.0f, target %.0f (%+.2f%%)",
                    it, static_cast<unsigned long long>(cap), bytes, target, 100.0 * miss);
      ctx.observer.trace(line);
    }
    ctx.observer.report_progress("jpeg2000 rate", static_cast<size_t>(it + 1), 8);
    if (std::fabs(miss) < best_miss) {
      best_miss = std::fabs(miss);
      best = std::move(file.value());
    }
    if (best_miss <= tolerance / 2) break;
    const double streams_bytes = bytes - fixed;
    if (!(streams_bytes > 0)) break;
    if (miss > 0 && cap <= 1) break;
    // The share that would have hit the target.
    per_view = per_view * (target - fixed) / streams_bytes;
  }
  if (!best || best_miss > tolerance)
    return impossible_budget(options_, target, "and OpenJPEG's codestreams do not land within " +
                                                   std::to_string(static_cast<int>(tolerance * 100)) +
                                                   "% of it (closest: " + std::to_string(best_miss * 100) + "% off)");
  return std::move(*best);
}

Result<BuiltContainer> Jpeg2000Method::select_residual(const StageContext& ctx, const FittedModel&,
                                                       ContainerParts parts) {
  auto best = search_rate(ctx, parts);
  if (!best.ok()) return best.error();
  StageClock clock(ctx.report, "decode+score");
  auto psnr = score_baseline_file(ctx.session, best->file, options_.threads);
  if (!psnr.ok()) return psnr.error();
  ctx.report.psnr_texel_db = psnr.value();
  return best;
}

}  // namespace wtex::encoder
