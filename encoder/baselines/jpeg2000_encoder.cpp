#include "encoder/baselines/jpeg2000_encoder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/baselines/jpeg2000_codec.h"
#include "common/core/atomic_file.h"
#include "common/core/parallel.h"
#include "encoder/baselines/baseline_common.h"

namespace wtex::encoder {

namespace {

constexpr uint32_t kPrecision = 12;  // bits per sample: 16× finer than the 8-bit input

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The atlas of every view, planar 12-bit samples. Atlas slots without a face
// (the last row) copy the patch above them so they add no edge.
struct ViewAtlases {
  uint32_t width = 0, height = 0;
  float scale = 0;  // linear value = sample × scale
  std::vector<baselines::J2kImage> views;
};

ViewAtlases build_view_atlases(const SampledSession& in, int threads) {
  const AtlasLayout& atlas = in.geometry.atlas;
  const size_t G = in.grid.size(), m = static_cast<size_t>(atlas.patch_size);
  ViewAtlases a;
  a.width = static_cast<uint32_t>(atlas.width());
  a.height = static_cast<uint32_t>(atlas.height());
  const size_t plane = static_cast<size_t>(a.width) * a.height;
  // Two passes over the faces (rebuilding a face's blocks is cheap): the
  // range first, then the samples, so no float copy of all views is held.
  std::vector<float> face_max(atlas.faces, 0.0f);
  wtex::parallel_for(
      atlas.faces,
      [&](size_t b, size_t e) {
        std::vector<float> blocks[3];
        for (size_t f = b; f < e; ++f) {
          baseline_face_input(in, f, blocks);
          for (const auto& blk : blocks)
            for (float v : blk) face_max[f] = std::max(face_max[f], v);
        }
      },
      threads);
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
  wtex::parallel_for(
      atlas.faces,
      [&](size_t b, size_t e) {
        std::vector<float> blocks[3];
        for (size_t f = b; f < e; ++f) {
          baseline_face_input(in, f, blocks);
          const glm::ivec2 o = atlas.patch_origin(f);
          for (int c = 0; c < 3; ++c)
            for (size_t x = 0; x < m; ++x)
              for (size_t y = 0; y < m; ++y)
                for (size_t g = 0; g < G; ++g) {
                  const float v = std::clamp(blocks[c][(x * m + y) * G + g] * inv, 0.0f, hi);
                  a.views[g].samples[c * plane + (o.y + y) * a.width + o.x + x] = static_cast<uint16_t>(std::lround(v));
                }
        }
      },
      threads);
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

Result<EncodeReport> encode_jpeg2000(const SampledSession& in, const std::filesystem::path& output,
                                     const EncodeOptions& o, const ProgressFn& progress, EncodeReport report) {
  if (o.budget.kind != Budget::Kind::Ratio)
    return make_error(ErrorCode::InvalidArgument, "jpeg2000 takes its budget as --ratio (OpenJPEG's rate control); "
                                                  "--psnr and --coefficients are not supported for it");
  const double target = static_cast<double>(report.raw_bytes) / o.budget.value;
  auto t0 = std::chrono::steady_clock::now();
  ContainerParts parts;
  WTEX_TRY(baseline_base_parts(in, o, parts));
  const ViewAtlases atlases = build_view_atlases(in, o.threads);
  const size_t G = atlases.views.size();
  parts.contents.jpeg2000 = container::Jpeg2000Params{};
  container::Jpeg2000Params& j = *parts.contents.jpeg2000;
  j.width = atlases.width;
  j.height = atlases.height;
  j.channels = 3;
  j.precision = kPrecision;
  j.scale = atlases.scale;
  report.stages.push_back({"view atlases", seconds_since(t0)});

  // Bytes outside the codestreams: the file with one-byte placeholders.
  t0 = std::chrono::steady_clock::now();
  j.codestreams.assign(G, std::vector<uint8_t>(1, 0));
  auto empty = build_baseline_file(parts);
  if (!empty.ok()) return empty.error();
  const double fixed = static_cast<double>(empty->container_bytes) - static_cast<double>(G);
  if (fixed >= target)
    return impossible_budget(o, target, "but the mesh-free sections around the codestreams alone take " +
                                            std::to_string(static_cast<uint64_t>(fixed)) + " bytes");
  // Equal share per view, corrected by the measured total. OpenJPEG's cap
  // holds each codestream at or below its share; headers and the rate
  // allocation's granularity make it land a little below.
  double per_view = (target - fixed) / static_cast<double>(G);
  std::optional<MeasuredFile> best;
  double best_miss = 1e300;
  for (int it = 0; it < 8; ++it) {
    ++report.budget_iterations;
    const uint64_t cap = static_cast<uint64_t>(std::max(1.0, std::floor(per_view)));
    std::vector<std::vector<uint8_t>> streams(G);
    Status st = wtex::parallel_for_status(
        G,
        [&](size_t b, size_t e) -> Status {
          for (size_t g = b; g < e; ++g) {
            baselines::J2kEncodeOptions jo;
            jo.max_bytes = cap;
            auto cs = baselines::encode_j2k(atlases.views[g], jo);
            if (!cs.ok()) return cs.error();
            streams[g] = std::move(cs.value());
          }
          return ok_status();
        },
        o.threads);
    if (!st.ok()) return st.error();
    j.codestreams = std::move(streams);
    auto file = build_baseline_file(parts);
    if (!file.ok()) return file.error();
    const double bytes = static_cast<double>(file->container_bytes);
    const double miss = bytes / target - 1.0;  // target > 0: raw_bytes > 0, ratio > 0
    if (std::getenv("WTEX_DEBUG_SIZE"))
      std::fprintf(stderr, "jpeg2000 size search %d: cap %llu bytes/view, container %.0f, target %.0f (%+.2f%%)\n", it,
                   static_cast<unsigned long long>(cap), bytes, target, 100.0 * miss);
    if (progress) progress("jpeg2000 rate", static_cast<size_t>(it + 1), 8);
    if (std::fabs(miss) < best_miss) {
      best_miss = std::fabs(miss);
      best = std::move(file.value());
    }
    if (best_miss <= o.size_tolerance / 2) break;
    const double streams_bytes = bytes - fixed;
    if (!(streams_bytes > 0)) break;
    // The share that would have hit the target, aimed slightly low because
    // the cap is an upper bound.
    const double next = per_view * (target - fixed) / streams_bytes;
    if (miss > 0 && cap <= 1) break;
    per_view = next;
  }
  report.stages.push_back({"openjpeg rate search", seconds_since(t0)});
  if (!best || best_miss > o.size_tolerance)
    return impossible_budget(o, target, "and OpenJPEG's codestreams do not land within " +
                                            std::to_string(static_cast<int>(o.size_tolerance * 100)) +
                                            "% of it (closest: " + std::to_string(best_miss * 100) + "% off)");
  t0 = std::chrono::steady_clock::now();
  auto psnr = score_baseline_file(in, best->file, o.threads);
  if (!psnr.ok()) return psnr.error();
  report.stages.push_back({"decode+score", seconds_since(t0)});
  report.psnr_texel_db = psnr.value();
  report.file_bytes = best->file.size();
  report.container_bytes = best->container_bytes;
  report.ratio = static_cast<double>(report.raw_bytes) / static_cast<double>(report.container_bytes);
  t0 = std::chrono::steady_clock::now();
  WTEX_TRY(write_file_atomic(output, best->file.data(), best->file.size()));
  report.stages.push_back({"write", seconds_since(t0)});
  return report;
}

}  // namespace wtex::encoder
