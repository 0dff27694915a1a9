#include "encoder/pipeline/encoder.h"

#include "common/core/atomic_file.h"
#include "encoder/core/shadow_masks.h"
#include "encoder/methods/make_method.h"

namespace wtex::encoder {

namespace fs = std::filesystem;

namespace {

// The report's figures of the sampled session, and its first three stages.
EncodeReport sampling_report(const SampledSession& in, const EncodeOptions& o) {
  EncodeReport r;
  r.method = method_name(o.method);
  r.storage = storage_name(o.storage);
  r.stages.push_back({"load", in.stats.load_seconds});
  r.stages.push_back({"depth maps", in.stats.depth_seconds});
  r.stages.push_back({"sample+separate", in.stats.sample_seconds});
  r.faces = in.geometry.atlas.faces;
  r.sample_store = in.texel_stream ? "texel tensor" : in.sample_file ? "disk" : "memory";
  if (in.sample_file) r.sample_file_bytes = in.sample_file->file_bytes();
  r.grid_points = in.grid.size();
  r.valid_samples = in.samples().valid_samples();
  r.raw_bytes = r.valid_samples * 3;
  r.shadow_rays = in.stats.shadow_rays;
  r.saturated_samples = in.stats.saturated_samples;
  r.depth_rays = in.stats.depth_rays;
  r.depth_edge_samples = in.stats.depth_edge_samples;
  r.masked_samples = in.stats.masked_samples;
  return r;
}

Status check_patch_size(const SampledSession& in, const EncodeOptions& o) {
  const bool sampled_auto = in.geometry.atlas.mixed() || in.density == TexelDensity::Auto;
  if (o.sampling.texel_density == TexelDensity::Auto) {
    if (in.density == TexelDensity::Auto) return ok_status();
    return make_error(ErrorCode::InvalidArgument, "the session was sampled with one patch side, not --texel-density auto");
  }
  if (sampled_auto)
    return make_error(ErrorCode::InvalidArgument, "the session was sampled with --texel-density auto, not -m " +
                                                      std::to_string(o.sampling.patch_size));
  if (in.geometry.atlas.patch_size == o.sampling.patch_size) return ok_status();
  return make_error(ErrorCode::InvalidArgument, "the session was sampled with patch size " +
                                                    std::to_string(in.geometry.atlas.patch_size) + ", not " +
                                                    std::to_string(o.sampling.patch_size));
}

}  // namespace

SamplingOptions sampling_options(const EncodeOptions& o) {
  SamplingOptions so = o.sampling;
  // Only the fits leave shadowed samples out: without one, no shadow rays.
  so.shadow_test = so.shadow_test && make_method(o)->fits_model();
  return so;
}

Result<EncodeReport> encode_sampled(const SampledSession& in, const fs::path& output, const EncodeOptions& o,
                                    const EncodeObserver& observer) {
  WTEX_TRY(validate(o));
  WTEX_TRY(check_patch_size(in, o));
  EncodeReport report = sampling_report(in, o);
  const StageContext ctx{in, report, observer};
  const std::unique_ptr<Method> method = make_method(o);
  auto model = method->fit(ctx);
  if (!model.ok()) return model.error();
  auto parameters = method->code_parameters(ctx, model.value());
  if (!parameters.ok()) return parameters.error();
  auto file = method->select_residual(ctx, model.value(), std::move(parameters.value()));
  if (!file.ok()) return file.error();
  WTEX_TRY(method->write(ctx, file.value(), output));
  // The others wait for rank 0's write: its failure is theirs.
  if (in.cluster) {
    auto written = in.cluster->allgather({}, "the written file");
    if (!written.ok()) return written.error();
  }
  return report;
}

namespace {

// What several processes can encode: the wavelet-texture method, whose
// passes gather their per-face results (cluster.h).
Status check_distributable(const EncodeOptions& o, const Cluster* cluster) {
  if (!cluster || cluster->size() == 1 || o.method == MethodId::WaveletTexture) return ok_status();
  return make_error(ErrorCode::Unsupported, std::string("--method ") + method_name(o.method) +
                                                " runs in one process; under mpirun (" +
                                                std::to_string(cluster->size()) +
                                                " processes) only wavelet-texture is distributed");
}

}  // namespace

Result<EncodeReport> encode_session(const fs::path& session_dir, const fs::path& output, const EncodeOptions& o,
                                    const EncodeObserver& observer, const Cluster* cluster) {
  // What can be checked without the session, before loading it: a wrong
  // option or output path then fails at once, not after the sampling.
  WTEX_TRY(validate(o));
  WTEX_TRY(check_distributable(o, cluster));
  WTEX_TRY(check_output_file(output));
  auto sampled = sample_session(session_dir, sampling_options(o), o.threads, observer.progress, cluster);
  if (!sampled.ok()) return sampled.error();
  // The images, depth maps and shadow masks are not needed after sampling
  // (only wtex-eval's image-space score reads the depth maps again): 1.4 GB
  // at 36 views of 1280×960.
  SampledSession& s = *sampled.value();
  s.images = {};
  s.depth = {};
  s.shadow_masks.reset();
  s.setup.depth = nullptr;
  s.setup.shadow_masks = nullptr;
  return encode_sampled(*sampled.value(), output, o, observer);
}

}  // namespace wtex::encoder
