#include "encoder/core/container_assembly.h"

#include <algorithm>
#include <cmath>

#include "common/container/mesh_section.h"
#include "common/decode/albedo_codec.h"

namespace wtex::encoder {

namespace {

container::SpecularModel container_model(SpecularModel m) {
  switch (m) {
    case SpecularModel::None: return container::SpecularModel::None;
    case SpecularModel::TorranceSparrowSimple: return container::SpecularModel::SimplifiedTorranceSparrow;
    case SpecularModel::TorranceSparrowFull: return container::SpecularModel::TorranceSparrow;
  }
  return container::SpecularModel::None;
}

// 1-byte codes with one scale per array: value = byte · scale (paper §3.3).
float byte_scale(float max_value) { return max_value > 0 ? max_value / 255.0f : 1.0f / 255.0f; }
uint8_t to_byte(float v, float scale) {
  return static_cast<uint8_t>(std::clamp(std::lround(v / scale), 0L, 255L));  // scale > 0 by byte_scale
}

container::MeshData mesh_data(const Mesh& mesh, const AtlasLayout& atlas) {
  container::MeshData d;
  d.vertex_count = static_cast<uint32_t>(mesh.vertex_count());
  for (const glm::vec3& p : mesh.positions) d.positions.insert(d.positions.end(), {p.x, p.y, p.z});
  for (const glm::vec3& n : mesh.normals) d.normals.insert(d.normals.end(), {n.x, n.y, n.z});
  d.indices = mesh.indices;
  const float w = static_cast<float>(atlas.width()), h = static_cast<float>(atlas.height());  // > 0: faces >= 1
  for (size_t f = 0; f < mesh.triangle_count(); ++f) {
    const glm::ivec2 o = atlas.patch_origin(f);
    const float m = static_cast<float>(atlas.side(f));
    // Corner 0 at the patch origin, corner 1 at +x, corner 2 at +y (atlas_section.h).
    d.corner_uvs.insert(d.corner_uvs.end(), {o.x / w, o.y / h, (o.x + m) / w, o.y / h, o.x / w, (o.y + m) / h});
  }
  return d;
}

// Atlas-ordered RGB of the albedo, unused half-patches mirrored (as the
// paper's byte array and the residual do), so each patch is smooth for the DWT.
std::vector<float> albedo_atlas_rgb(const TexelGeometry& geometry, const std::vector<glm::vec3>& albedo) {
  const AtlasLayout& atlas = geometry.atlas;
  const size_t w = static_cast<size_t>(atlas.width());
  std::vector<float> rgb(w * static_cast<size_t>(atlas.height()) * 3, 0.0f);
  for (size_t f = 0; f < atlas.faces; ++f) {
    const glm::ivec2 org = atlas.patch_origin(f);
    const int m = atlas.side(f);
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) {
        const glm::ivec2 src = atlas.source_texel(x, y, m);
        const glm::vec3& k = albedo[geometry.index(f, src.x, src.y)];
        const size_t ai = (static_cast<size_t>(org.y + y) * w + static_cast<size_t>(org.x + x)) * 3;
        for (int ch = 0; ch < 3; ++ch) rgb[ai + ch] = k[ch];
      }
  }
  return rgb;
}

// Lossy albedo (compact storage). The decoded albedo comes from running the
// decoder on the blob, so the residual is taken against exactly what
// wtex-eval and the runtime will see.
Status code_albedo_compact(const TexelGeometry& geometry, float albedo_step, const std::vector<glm::vec3>& albedo,
                           container::DiffuseParams& d, ContainerParts& parts) {
  const AtlasLayout& atlas = geometry.atlas;
  decode::AlbedoCodingOptions co;
  // One patch, or with per-face sides one packing cell of whole patches.
  co.tile = static_cast<uint32_t>(atlas.albedo_tile());
  co.step = albedo_step > 0 ? albedo_step : kDefaultAlbedoStep;
  auto coded = decode::encode_albedo(albedo_atlas_rgb(geometry, albedo), d.width, d.height, co);
  if (!coded.ok()) return coded.error();
  d = std::move(coded.value());
  auto decoded = decode::decode_coded_albedo(d, "coded albedo (writing)");
  if (!decoded.ok()) return decoded.error();
  const std::vector<float>& rgb = decoded.value();
  // Sized only now: while the atlas was coded it would have been a third
  // texel array held at once (12 B per texel each; GBs at a million faces).
  parts.decoded_albedo.resize(albedo.size());
  for (size_t f = 0; f < atlas.faces; ++f) {
    const glm::ivec2 org = atlas.patch_origin(f);
    const int m = atlas.side(f);
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) {
        const size_t ai = (static_cast<size_t>(org.y + y) * d.width + static_cast<size_t>(org.x + x)) * 3;
        parts.decoded_albedo[geometry.index(f, x, y)] = glm::vec3(rgb[ai], rgb[ai + 1], rgb[ai + 2]);
      }
  }
  parts.albedo_bytes = d.coded.size();
  return ok_status();
}

// The encoder block of the metadata: the settings a decoder or wtex-eval
// needs to reproduce the sampling and read the coefficients.
nlohmann::json encoder_metadata(const EncodeOptions& o, SpecularModel model) {
  nlohmann::json e = {{"storage", storage_name(o.storage)},
                      {"patch_size", o.sampling.patch_size},
                      {"wavelet", wavelet::wavelet_name(o.transform.wavelet)},
                      {"levels", o.transform.levels},
                      {"padding", wavelet::padding_name(o.transform.padding)},
                      {"specular_model", specular_model_name(model)},
                      // The sampler settings decide which texel samples are
                      // valid; wtex-eval re-samples with the same ones.
                      // (min_cos_incidence: the diffuse fit's, for its albedo score.)
                      {"sampling", {{"min_cos_view", o.sampling.min_cos_view},
                                    {"depth_tolerance_px", o.sampling.depth_tolerance_px},
                                    {"min_cos_incidence", o.fit.min_cos_incidence}}}};
  // Per-face sides are in the atlas section; -m does not apply.
  if (o.sampling.texel_density == TexelDensity::Auto) {
    e.erase("patch_size");
    e["texel_density"] = texel_density_name(o.sampling.texel_density);
  }
  // Held-out encodes record which axis-0 samples they kept (holdout.h).
  if (o.sampling.holdout.enabled()) e["holdout"] = {{"every", o.sampling.holdout.every}, {"axis", 0}};
  return e;
}

// What a viewer needs to re-render the captured views (--view-index) and to
// place lights: the light rig, the calibrated camera, and which view and
// lights each grid point (row-major over the sampling axes) was seen with.
nlohmann::json session_extra(const Session& session, const CaptureGrid& grid) {
  nlohmann::json lights = nlohmann::json::array();
  for (const PointLight& l : session.lights)
    lights.push_back({{"position", {l.position.x, l.position.y, l.position.z}},
                      {"frame", light_frame_name(l.frame)},
                      {"intensity", {l.intensity.x, l.intensity.y, l.intensity.z}},
                      {"falloff", light_falloff_name(l.falloff)}});
  nlohmann::json camera = nlohmann::json::object();
  if (session.camera) {
    const Intrinsics& k = session.camera->intrinsics;
    nlohmann::json poses = nlohmann::json::array();
    for (const glm::dmat4& p : all_view_poses(*session.camera)) {
      nlohmann::json rows = nlohmann::json::array();
      for (int r = 0; r < 4; ++r) rows.push_back({p[0][r], p[1][r], p[2][r], p[3][r]});  // glm is column-major
      poses.push_back(rows);
    }
    camera = {{"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}, {"width", k.width}, {"height", k.height},
              {"poses", poses}};
  }
  // A texel session's grid point g is view g under its one light: nothing
  // to list (262,144 entries for the paper's 4-D grid would cost more than
  // its coefficients).
  if (session.kind == SessionKind::Texel) return {{"lights", lights}, {"session_kind", "texel"}};
  nlohmann::json points = nlohmann::json::array();
  for (const GridPoint& g : grid.points) points.push_back({{"view", g.view}, {"lights", g.lights}});
  return {{"lights", lights}, {"camera", camera}, {"grid_points", points}};
}

Result<container::AtlasLayout> atlas_section(const AtlasLayout& atlas, const SampleStore& samples) {
  container::AtlasLayout a;
  a.patch_size = static_cast<uint32_t>(atlas.patch_size);
  a.width = static_cast<uint32_t>(atlas.width());
  a.height = static_cast<uint32_t>(atlas.height());
  for (size_t f = 0; f < atlas.faces; ++f) {
    const glm::ivec2 p = atlas.patch_origin(f);
    a.origins.push_back({static_cast<uint32_t>(p.x), static_cast<uint32_t>(p.y)});
    uint32_t flags = samples.face_observed(f) ? 0u : container::kFaceUnobserved;
    if (atlas.square_patches) flags |= container::kFaceSquarePatch;
    a.face_flags.push_back(flags);
  }
  if (!atlas.mixed()) return a;
  return container::atlas_with_sides(std::move(a), std::vector<uint32_t>(atlas.sides.begin(), atlas.sides.end()));
}

// Paper storage: 1 byte per albedo value with one scale (paper §3.3).
void code_albedo_paper(const TexelGeometry& geometry, const std::vector<glm::vec3>& albedo, container::DiffuseParams& d,
                       ContainerParts& parts) {
  const AtlasLayout& atlas = geometry.atlas;
  float max_kd = 0;
  for (const glm::vec3& k : albedo) max_kd = std::max({max_kd, k.r, k.g, k.b});
  d.codec = container::DiffuseCodec::UInt8Scaled;
  d.scale = byte_scale(max_kd);
  d.quantized.assign(static_cast<size_t>(d.width) * d.height * 3, 0);
  for (size_t f = 0; f < atlas.faces; ++f) {
    const glm::ivec2 org = atlas.patch_origin(f);
    const int m = atlas.side(f);
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) {
        const glm::ivec2 src = atlas.source_texel(x, y, m);
        const size_t gi = geometry.index(f, src.x, src.y);
        const size_t ai = (static_cast<size_t>(org.y + y) * d.width + static_cast<size_t>(org.x + x)) * 3;
        for (int ch = 0; ch < 3; ++ch) {
          const uint8_t q = to_byte(albedo[gi][ch], d.scale);
          d.quantized[ai + ch] = q;
          parts.decoded_albedo[geometry.index(f, x, y)][ch] = static_cast<float>(q) * d.scale;
        }
      }
  }
  parts.albedo_bytes = d.quantized.size();
}

// The lobe as stored: K_s in 1 byte per channel with one scale, σ as float32.
container::SpecularParams code_lobe(const SpecularLobe& lobe, SpecularLobe& decoded) {
  container::SpecularParams s;
  s.model = container_model(lobe.model);
  s.channels = 3;
  if (lobe.model == SpecularModel::None) return s;
  s.codec = container::SpecularCodec::Paper;
  s.ks_scale = byte_scale(std::max({lobe.ks.r, lobe.ks.g, lobe.ks.b}));
  for (int ch = 0; ch < 3; ++ch) {
    s.ks_quantized[ch] = to_byte(lobe.ks[ch], s.ks_scale);
    decoded.ks[ch] = static_cast<float>(s.ks_quantized[ch]) * s.ks_scale;
  }
  s.sigma = lobe.sigma;
  if (lobe.model == SpecularModel::TorranceSparrowFull) s.fresnel_ior = lobe.eta;
  return s;
}

// The albedo and lobe sections, and what a decoder reconstructs from them.
Status code_reflection_parameters(const TexelGeometry& geometry, const EncodeOptions& o, float albedo_step,
                                  const FittedModel& model, ContainerParts& parts) {
  container::ContainerContents& c = parts.contents;
  // Albedo atlas: unused half-patches mirror the used half (as the residual does).
  container::DiffuseParams d;
  d.width = c.atlas.width;
  d.height = c.atlas.height;
  d.channels = 3;
  if (o.storage == Storage::Compact) WTEX_TRY(code_albedo_compact(geometry, albedo_step, model.albedo, d, parts));
  else code_albedo_paper(geometry, model.albedo, d, parts);
  c.diffuse = std::move(d);
  c.specular = code_lobe(model.lobe, parts.decoded_lobe);
  return ok_status();
}

}  // namespace

ParameterCoder::ParameterCoder(const SampledSession& session, const EncodeOptions& options, bool with_model,
                               const BlockTransform* transform)
    : session_(session), options_(options), with_model_(with_model), transform_(transform) {}

Result<ContainerParts> ParameterCoder::code(const FittedModel& model, float albedo_step) const {
  ContainerParts parts;
  container::ContainerContents& c = parts.contents;
  c.metadata.method = method_name(options_.method);
  for (const SamplingAxis& a : session_.session.axes)
    c.metadata.sampling_axes.push_back({a.name, a.unit, a.periodic, a.values, container::default_axis_role(a.name)});
  c.metadata.encoder = encoder_metadata(options_, model.lobe.model);
  c.metadata.provenance = {{"tool", "wtex-encode"}, {"session", session_.session.dir.string()}};
  c.metadata.extra = session_extra(session_.session, session_.grid);
  c.mesh = mesh_data(session_.mesh, session_.geometry.atlas);
  auto atlas = atlas_section(session_.geometry.atlas, session_.samples());
  if (!atlas.ok()) return atlas.error();
  c.atlas = std::move(atlas.value());
  // Compact storage codes the per-face arrays (12-13 B per face raw: 50 kB
  // on fish, 14 MB at a million faces) and the metadata's JSON (17 kB on
  // fish); paper storage keeps both as they were.
  c.atlas.coded = options_.storage == Storage::Compact;
  c.metadata.coded = options_.storage == Storage::Compact;

  // Compact coding writes every texel of the decoded albedo itself.
  const bool compact_albedo = with_model_ && options_.storage == Storage::Compact;
  if (!compact_albedo) parts.decoded_albedo = model.albedo;
  parts.decoded_lobe = model.lobe;
  parts.entry_encoding = options_.storage != Storage::Compact   ? container::EntryEncoding::QuantizedInt32
                         : options_.search.zstd_coefficients ? container::EntryEncoding::Compact
                                                             : container::EntryEncoding::ContextCoded;
  if (with_model_) WTEX_TRY(code_reflection_parameters(session_.geometry, options_, albedo_step, model, parts));
  WTEX_TRY(measure_fixed_bytes(parts));
  return parts;
}

Status ParameterCoder::measure_fixed_bytes(ContainerParts& parts) const {
  if (transform_) {
    std::vector<container::CoefficientBlock> empty(session_.geometry.atlas.faces * 3);
    for (size_t i = 0; i < empty.size(); ++i) {
      empty[i].face = static_cast<uint32_t>(i / 3);
      empty[i].channel = static_cast<uint32_t>(i % 3);
    }
    WTEX_TRY(attach_coefficients(*transform_, std::move(empty), parts));
  }
  auto built = build_container_bytes(parts);
  if (!built.ok()) return built.error();
  parts.fixed_bytes_without_entries = built->file.size() - built->mesh_bytes;
  return ok_status();
}

Status attach_coefficients(const BlockTransform& transform, std::vector<container::CoefficientBlock> blocks,
                           ContainerParts& parts) {
  container::CoefficientSet set;
  set.encoding = parts.entry_encoding;
  set.channels = 3;
  set.axes = transform.axes;
  set.decomposition = transform.decomposition;
  set.blocks = std::move(blocks);
  parts.contents.coefficients = std::move(set);
  return ok_status();
}

Result<BuiltContainer> build_container_bytes(const ContainerParts& parts) {
  auto writer = container::make_writer(parts.contents);
  if (!writer.ok()) return writer.error();
  auto file = writer->build();
  if (!file.ok()) return file.error();
  auto mesh = container::serialize_mesh(parts.contents.mesh);
  if (!mesh.ok()) return mesh.error();
  BuiltContainer b;
  b.file = std::move(file.value());
  const uint64_t align = container::kDefaultAlignment;
  b.mesh_bytes = (mesh->size() + align - 1) / align * align;
  return b;
}

}  // namespace wtex::encoder
