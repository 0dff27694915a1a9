#include "encoder/methods/baseline_common.h"

#include <atomic>
#include <cstdio>

#include "common/baselines/baseline_decoder.h"
#include "common/container/container_reader.h"
#include "common/core/parallel.h"
#include "common/wavelet/sparse_selection.h"
#include "encoder/core/residual_blocks.h"

namespace wtex::encoder {

Status check_baseline_storage(const EncodeOptions& o) {
  if (o.storage == Storage::Compact) return ok_status();
  return make_error(ErrorCode::InvalidArgument,
                    std::string(method_name(o.method)) +
                        " has no paper storage mode (the paper has no such baseline); it always stores its own "
                        "quantized, entropy-coded data: use --storage compact");
}

Status baseline_base_parts(const SampledSession& in, const EncodeOptions& o, ContainerParts& parts) {
  if (in.samples().valid_samples() == 0)
    return make_error(ErrorCode::InvalidArgument, in.session.dir.string() + ": the session has no valid texel sample");
  auto coded = ParameterCoder(in, o, false, nullptr).code(empty_model(in), 0.0f);
  if (!coded.ok()) return coded.error();
  parts = std::move(coded.value());
  // The encoder block of a baseline names only what its decoder and
  // wtex-eval's re-sampling need.
  parts.contents.metadata.encoder = {
      {"patch_size", o.sampling.patch_size},
      {"sampling", {{"min_cos_view", o.sampling.min_cos_view}, {"depth_tolerance_px", o.sampling.depth_tolerance_px}}}};
  parts.contents.diffuse.reset();
  parts.contents.specular.reset();
  parts.contents.coefficients.reset();
  return ok_status();
}

Status baseline_face_input(const SampledSession& in, size_t face, std::vector<float> (&blocks)[3]) {
  static const std::vector<glm::vec3> unused;  // Input blocks never read the albedo
  ResidualContext ctx;
  ctx.setup = &in.setup;
  ctx.albedo = &unused;
  ctx.content = BlockContent::Input;
  std::vector<uint8_t> present;
  return build_face_blocks(ctx, in.samples(), face, blocks, present);
}

Result<BuiltContainer> build_baseline_file(const ContainerParts& parts) {
  auto built = build_container_bytes(parts);
  if (!built.ok()) return built.error();
  // The reader's own cross-section checks, before any byte is counted or written.
  auto check = container::parse_container(built->file, "baseline container (before writing)");
  if (!check.ok()) return check.error();
  return built;
}

Result<double> score_baseline_file(const SampledSession& in, const std::vector<uint8_t>& file, int threads) {
  auto view = container::parse_container(file, "baseline container");
  if (!view.ok()) return view.error();
  auto decoder = baselines::make_baseline_decoder(view.value(), "baseline container", threads);
  if (!decoder.ok()) return decoder.error();
  if (!decoder.value()) return make_error(ErrorCode::InvalidData, "baseline container has no baseline section");
  const SampleStore& samples = in.samples();
  const size_t faces = samples.face_count();
  const size_t G = in.grid.size();
  const uint32_t m = static_cast<uint32_t>(in.geometry.atlas.patch_size);
  std::vector<double> err(faces, 0.0);
  Status st = wtex::parallel_for_status(
      faces,
      [&](size_t b, size_t e) -> Status {
        std::array<std::vector<float>, 3> blocks;
        for (size_t f = b; f < e; ++f) {
          if (!samples.face_observed(f)) continue;
          WTEX_TRY(decoder.value()->decode_face(f, blocks));
          WTEX_TRY(samples.visit(f, [&](const CachedSample& s) {
            const uint32_t x = s.texel % m, y = s.texel / m;
            const size_t o = (static_cast<size_t>(x) * m + y) * G + s.grid;
            const glm::vec3 t = s.total();
            for (int c = 0; c < 3; ++c) {
              const double d = static_cast<double>(blocks[c][o]) - t[c];
              err[f] += d * d;
            }
          }));
        }
        return ok_status();
      },
      threads);
  if (!st.ok()) return st.error();
  double total = 0;
  for (double e : err) total += e;
  return wavelet::psnr_db(total, 1.0, samples.valid_samples() * 3);
}

Error impossible_budget(const EncodeOptions& o, double target_bytes, const std::string& why) {
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%g", o.budget.value);
  return make_error(ErrorCode::InvalidArgument, std::string("impossible budget: ") + method_name(o.method) + " at ratio " +
                                                    ratio + ":1 allows " +
                                                    std::to_string(static_cast<uint64_t>(target_bytes)) + " bytes, " + why);
}

}  // namespace wtex::encoder
