#include "encoder/core/evaluation.h"

#include <array>
#include <atomic>
#include <cmath>
#include <optional>

#include "common/baselines/baseline_decoder.h"
#include "common/container/container_reader.h"
#include "common/core/parallel.h"
#include "common/decode/block_decoder.h"
#include "common/decode/decoded_parameters.h"
#include "common/decode/patch_sides.h"
#include "common/image/sample.h"
#include "common/session/session_io.h"
#include "common/wavelet/sparse_selection.h"
#include "encoder/core/albedo_score.h"
#include "encoder/core/decoded_model.h"
#include "encoder/core/encode_options.h"
#include "encoder/core/image_space_score.h"
#include "encoder/core/residual_blocks.h"

namespace wtex::encoder {

namespace fs = std::filesystem;

nlohmann::json EvaluationReport::to_json() const {
  auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json("inf"); };
  nlohmann::json views_json = nlohmann::json::array();
  for (const GridScore& v : views)
    views_json.push_back({{"grid", v.grid},
                          {"view", v.view},
                          {"values", v.values},
                          {"psnr_db", finite(v.psnr_db)},
                          {"psnr_image_db", finite(v.psnr_image_db)}});
  nlohmann::json j = {{"method", method},     {"ratio", ratio},           {"raw_bytes", raw_bytes},
                      {"bytes", bytes},       {"file_bytes", file_bytes}, {"section_bytes", section_bytes},
                      {"psnr_db", finite(psnr_db)},
                      {"psnr_image_db", image_scored ? finite(psnr_image_db) : nlohmann::json(nullptr)},
                      {"valid_samples", valid_samples}, {"views", views_json}};
  if (albedo_psnr_db) j["albedo_psnr_db"] = finite(*albedo_psnr_db);
  if (albedo_psnr_db) {
    j["albedo"] = {{"seen_psnr_db", finite(*albedo_psnr_db)},
                   {"measured_texels", albedo_measured_texels},
                   {"unmeasured_texels", albedo_unmeasured_texels}};
    if (albedo_measured_psnr_db) j["albedo"]["measured_psnr_db"] = finite(*albedo_measured_psnr_db);
    if (albedo_unmeasured_psnr_db) j["albedo"]["unmeasured_psnr_db"] = finite(*albedo_unmeasured_psnr_db);
  }
  if (holdout_every > 0) j["holdout"] = {{"every", holdout_every}};
  if (model_split)
    j["model_split"] = {{"model_psnr_db", finite(model_split->model_psnr_db)},
                        {"diffuse_psnr_db", finite(model_split->diffuse_psnr_db)},
                        {"specular_psnr_db", finite(model_split->specular_psnr_db)},
                        {"values", model_split->values}};
  if (!ground_truth.empty()) j["ground_truth"] = ground_truth;
  return j;
}

namespace {

// Albedo and lobe against the simulator's truth. The true albedo map is in
// the mesh's texture space; a texel's texture coordinate interpolates the
// triangle's corner texcoords at the texel's barycentric offsets.
Status score_ground_truth(const SampledSession& s, const std::vector<glm::vec3>& albedo, const SpecularLobe& lobe,
                          bool has_albedo, float min_cos_incidence, const fs::path& albedo_csv,
                          EvaluationReport& r) {
  if (!s.session.ground_truth) return ok_status();
  const GroundTruth& gt = *s.session.ground_truth;
  if (gt.specular) {
    r.ground_truth["specular_true"] = {{"model", gt.specular->model},
                                       {"ks", {gt.specular->ks.x, gt.specular->ks.y, gt.specular->ks.z}},
                                       {"sigma", gt.specular->sigma}};
    r.ground_truth["specular_decoded"] = {{"model", specular_model_name(lobe.model)},
                                          {"ks", {lobe.ks.r, lobe.ks.g, lobe.ks.b}},
                                          {"sigma", lobe.sigma}};
  }
  if (gt.albedo_file.empty() || !has_albedo || !s.mesh.has_texcoords()) return ok_status();
  auto score = score_albedo(s, albedo, min_cos_incidence, albedo_csv);
  if (!score.ok()) return score.error();
  r.albedo_psnr_db = score->seen_psnr_db;
  r.albedo_measured_psnr_db = score->measured_psnr_db;
  r.albedo_unmeasured_psnr_db = score->unmeasured_psnr_db;
  r.albedo_measured_texels = score->measured_texels;
  r.albedo_unmeasured_texels = score->unmeasured_texels;
  return ok_status();
}

}  // namespace

Result<EvaluationReport> evaluate_container(const fs::path& container_path, const fs::path& session_dir,
                                            const EvaluationOptions& options, const StageProgress& progress) {
  auto c = container::read_container(container_path);
  if (!c.ok()) return c.error();
  const container::ContainerView& v = c->view();
  const std::string name = container_path.string();

  float min_cos_incidence = FitOptions{}.min_cos_incidence;
  SamplingOptions so = container_sampling(v, &min_cos_incidence);
  // The albedo score needs to know which seen samples were lit (the fit's
  // cast-shadow test), so a session with a true albedo map is sampled with it.
  // (A session.json that does not load fails in sample_session with its error.)
  if (auto meta = load_session(session_dir); meta.ok() && meta->ground_truth && !meta->ground_truth->albedo_file.empty())
    so.shadow_test = true;
  auto sampled = sample_session(session_dir, so, options.threads, progress);
  if (!sampled.ok()) return sampled.error();
  SampledSession& s = *sampled.value();
  if (s.geometry.atlas.faces != v.atlas.face_count())
    return make_error(ErrorCode::InvalidData, name + ": the container has " + std::to_string(v.atlas.face_count()) +
                                                  " faces but the session's mesh has " +
                                                  std::to_string(s.geometry.atlas.faces) + ": not the same object");

  // Decoded reflection parameters, per face texel.
  auto decoded = decode_model(v, s, name);
  if (!decoded.ok()) return decoded.error();
  std::vector<glm::vec3>& albedo = decoded->albedo;
  const SpecularLobe lobe = decoded->lobe;
  ResidualContext rctx;
  rctx.setup = &s.setup;
  rctx.albedo = &albedo;
  rctx.lobe = lobe;

  std::optional<decode::PatchSideDecoders<decode::BlockDecoder>> decoder;
  if (v.coefficients) {
    auto d = decode::BlockDecoder::make(*v.coefficients);
    if (!d.ok()) return make_error(d.error().code(), name + ": " + d.error().detail());
    if (d->spec().shape.size() != 2 + s.grid.axis_sizes.size() ||
        d->spec().shape[0] != static_cast<size_t>(s.geometry.atlas.patch_size))
      return make_error(ErrorCode::InvalidData, name + ": coefficient blocks do not match the session's sampling grid");
    for (size_t a = 0; a < s.grid.axis_sizes.size(); ++a)
      if (d->spec().shape[2 + a] != v.metadata.sampling_axes[a].values.size())
        return make_error(ErrorCode::InvalidData, name + ": coefficient axis " + std::to_string(2 + a) +
                                                      " has length " + std::to_string(d->spec().shape[2 + a]) +
                                                      " but the container's sampling axis has " +
                                                      std::to_string(v.metadata.sampling_axes[a].values.size()));
    auto sides = decode::PatchSideDecoders<decode::BlockDecoder>::make(d.value(), v.atlas);
    if (!sides.ok()) return make_error(sides.error().code(), name + ": " + sides.error().detail());
    decoder = std::move(sides.value());
  }
  // Baseline containers (eigen-texture, jpeg2000) hold no model: their
  // decoded blocks are the reconstructed input, scored in place of the residual.
  auto baseline = baselines::make_baseline_decoder(v, name, options.threads);
  if (!baseline.ok()) return baseline.error();
  const baselines::BaselineDecoder* baseline_decoder = baseline.value().get();

  const size_t G = s.grid.size();
  const size_t faces = s.geometry.atlas.faces;
  // The container's grid may be a subset of the session's (a held-out
  // encode): its blocks are then blended onto the session's grid.
  size_t container_grid = 1;
  for (const container::SamplingAxis& a : v.metadata.sampling_axes) container_grid *= a.values.size();
  auto grid_weights = session_grid_weights(s.session, v.metadata.sampling_axes, name);
  if (!grid_weights.ok()) return grid_weights.error();
  const bool same_grid = container_grid == G;
  if (options.holdout.enabled() && same_grid)
    return make_error(ErrorCode::InvalidArgument, name + ": --holdout every=" + std::to_string(options.holdout.every) +
                                                      " needs a container encoded with --holdout, but it holds all " +
                                                      std::to_string(G) + " samples of the session");
  if (!options.holdout.enabled() && !same_grid)
    return make_error(ErrorCode::InvalidArgument,
                      name + ": the container holds " + std::to_string(container_grid) + " of the session's " +
                          std::to_string(G) + " samples (a held-out encode): score it with --holdout every=K");
  const size_t grid_stride0 = s.grid.axis_sizes.empty() ? 1 : G / s.grid.axis_sizes[0];  // axis sizes >= 1
  auto scored_point = [&](size_t g) { return !options.holdout.enabled() || options.holdout.held_out(static_cast<int>(g / grid_stride0)); };
  auto to_session_grid = [&](std::vector<float>& block) {
    if (same_grid || block.empty()) return;
    std::vector<float> expanded;
    expand_to_session_grid(block, container_grid, grid_weights.value(), expanded);
    block = std::move(expanded);
  };
  std::vector<std::vector<double>> err(faces, std::vector<double>(G, 0.0));
  Status scored = wtex::parallel_for_status(
      faces,
      [&](size_t b, size_t e) -> Status {
        ObservationGeometry geo;
        std::vector<float> residual[3];
        std::array<std::vector<float>, 3> baseline_blocks;
        for (size_t f = b; f < e; ++f) {
          if (baseline_decoder) {
            WTEX_TRY(baseline_decoder->decode_face(f, baseline_blocks));
            for (int ch = 0; ch < 3; ++ch) residual[ch] = std::move(baseline_blocks[ch]);
          }
          for (uint32_t ch = 0; ch < 3 && !baseline_decoder; ++ch) {
            residual[ch].clear();
            if (!decoder) continue;
            auto blk = v.coefficients->find_block(static_cast<uint32_t>(f), ch);
            if (!blk) continue;  // no block: a zero residual
            auto r = decoder->for_face(f).decode(*v.coefficients, *blk, options.budget);
            if (!r.ok()) return r.error();
            residual[ch] = std::move(r.value().storage());
          }
          for (auto& block : residual) to_session_grid(block);
          WTEX_TRY(s.samples().visit(f, [&](const CachedSample& cs) {
            if (!scored_point(cs.grid)) return;
            const glm::vec3 pred_model = model_at(rctx, f, cs, geo);
            const uint32_t m = static_cast<uint32_t>(s.geometry.atlas.side(f));
            const uint32_t x = cs.texel % static_cast<uint32_t>(m), y = cs.texel / static_cast<uint32_t>(m);
            const size_t o = (static_cast<size_t>(x) * m + y) * G + cs.grid;
            const glm::vec3 truth = cs.total();
            for (int ch = 0; ch < 3; ++ch) {
              const float pred = pred_model[ch] + (residual[ch].empty() ? 0.0f : residual[ch][o]);
              const double d = static_cast<double>(pred) - truth[ch];
              err[f][cs.grid] += d * d;
            }
          }));
        }
        return ok_status();
      },
      options.threads);
  if (!scored.ok()) return make_error(scored.error().code(), name + ": " + scored.error().detail());

  EvaluationReport r;
  r.method = v.metadata.method;
  r.valid_samples = s.samples().valid_samples();
  r.raw_bytes = r.valid_samples * 3;
  r.file_bytes = c->bytes().size();
  uint64_t mesh_bytes = 0;
  const uint64_t align = v.layout.header.alignment;
  for (const container::SectionInfo& si : v.layout.sections) {
    const uint64_t padded = align > 0 ? (si.record.size + align - 1) / align * align : si.record.size;
    r.section_bytes[container::section_type_name(si.record.type)] = si.record.size;
    if (si.record.type == static_cast<uint32_t>(container::SectionType::Mesh)) mesh_bytes = padded;
  }
  r.bytes = r.file_bytes - mesh_bytes;
  r.ratio = r.bytes > 0 ? static_cast<double>(r.raw_bytes) / static_cast<double>(r.bytes) : 0.0;
  std::vector<uint64_t> per_grid(G, 0);
  for (size_t f = 0; f < s.samples().face_count(); ++f)
    WTEX_TRY(s.samples().visit(f, [&](const CachedSample& cs) { per_grid[cs.grid] += 3; }));
  r.holdout_every = options.holdout.every;
  uint64_t scored_values = r.raw_bytes;
  if (options.holdout.enabled()) {
    // The container codes the kept samples (its ratio is over those); the
    // score is over the held-out ones.
    scored_values = 0;
    uint64_t kept_values = 0;
    for (size_t g = 0; g < G; ++g) (scored_point(g) ? scored_values : kept_values) += per_grid[g];
    r.raw_bytes = kept_values;
    r.valid_samples = scored_values / 3;  // the samples scored
    r.ratio = r.bytes > 0 ? static_cast<double>(kept_values) / static_cast<double>(r.bytes) : 0.0;
  }
  double total = 0;
  for (size_t g = 0; g < G; ++g) {
    if (!scored_point(g)) continue;
    GridScore gs;
    gs.grid = g;
    gs.view = s.grid.points[g].view;
    gs.values = per_grid[g];
    for (size_t f = 0; f < faces; ++f) gs.squared_error += err[f][g];
    gs.psnr_db = wavelet::psnr_db(gs.squared_error, 1.0, gs.values);
    total += gs.squared_error;
    r.views.push_back(gs);
  }
  r.psnr_db = wavelet::psnr_db(total, 1.0, scored_values);
  WTEX_TRY(score_ground_truth(s, albedo, lobe, v.diffuse.has_value(), min_cos_incidence, options.albedo_csv, r));
  if (v.diffuse) {
    auto split = score_model_split(s, rctx, options.threads);
    if (!split.ok()) return make_error(split.error().code(), name + ": " + split.error().detail());
    r.model_split = split.value();
  }
  // A texel session has no images to re-render: its texel space is the image.
  if (options.image_space && s.session.kind == SessionKind::Image) {
    auto source = [&](size_t face, uint32_t ch) -> Result<std::vector<float>> {
      if (baseline_decoder) {
        std::array<std::vector<float>, 3> blocks;
        WTEX_TRY(baseline_decoder->decode_face(face, blocks));
        to_session_grid(blocks[ch]);
        return std::move(blocks[ch]);
      }
      if (!decoder) return std::vector<float>{};
      auto blk = v.coefficients->find_block(static_cast<uint32_t>(face), ch);
      if (!blk) return std::vector<float>{};
      auto t = decoder->for_face(face).decode(*v.coefficients, *blk, options.budget);
      if (!t.ok()) return t.error();
      std::vector<float> block = std::move(t.value().storage());
      to_session_grid(block);
      return block;
    };
    auto img = score_image_space(s, albedo, lobe, source, options.render_dir, options.threads);
    if (!img.ok()) return make_error(img.error().code(), name + ": " + img.error().detail());
    double e = 0;
    uint64_t n = 0;
    for (GridScore& gs : r.views) {  // the scored grid points only
      const size_t g = gs.grid;
      gs.image_values = img.value()[g].values;
      gs.psnr_image_db = wavelet::psnr_db(img.value()[g].squared_error, 1.0, img.value()[g].values);
      e += img.value()[g].squared_error;
      n += img.value()[g].values;
    }
    r.psnr_image_db = wavelet::psnr_db(e, 1.0, n);
    r.image_scored = true;
  }
  return r;
}

}  // namespace wtex::encoder
