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
  const float m = static_cast<float>(atlas.patch_size);
  for (size_t f = 0; f < mesh.triangle_count(); ++f) {
    const glm::ivec2 o = atlas.patch_origin(f);
    // Corner 0 at the patch origin, corner 1 at +x, corner 2 at +y (atlas_section.h).
    d.corner_uvs.insert(d.corner_uvs.end(), {o.x / w, o.y / h, (o.x + m) / w, o.y / h, o.x / w, (o.y + m) / h});
  }
  return d;
}

// Atlas-ordered RGB of the albedo, unused half-patches mirrored (as the
// paper's byte array and the residual do), so each patch is smooth for the DWT.
std::vector<float> albedo_atlas_rgb(const TexelGeometry& geometry, const std::vector<glm::vec3>& albedo) {
  const AtlasLayout& atlas = geometry.atlas;
  const int m = atlas.patch_size;
  const size_t w = static_cast<size_t>(atlas.width());
  std::vector<float> rgb(w * static_cast<size_t>(atlas.height()) * 3, 0.0f);
  for (size_t f = 0; f < atlas.faces; ++f) {
    const glm::ivec2 org = atlas.patch_origin(f);
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) {
        const glm::ivec2 src = mirror_texel(x, y, m);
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
Status code_albedo_compact(const TexelGeometry& geometry, const EncodeOptions& o, const std::vector<glm::vec3>& albedo,
                           container::DiffuseParams& d, ContainerParts& parts) {
  const AtlasLayout& atlas = geometry.atlas;
  const int m = atlas.patch_size;
  decode::AlbedoCodingOptions co;
  co.tile = static_cast<uint32_t>(m);
  co.step = o.albedo_step > 0 ? o.albedo_step : kDefaultAlbedoStep;
  auto coded = decode::encode_albedo(albedo_atlas_rgb(geometry, albedo), d.width, d.height, co);
  if (!coded.ok()) return coded.error();
  d = std::move(coded.value());
  auto decoded = decode::decode_coded_albedo(d, "coded albedo (writing)");
  if (!decoded.ok()) return decoded.error();
  const std::vector<float>& rgb = decoded.value();
  for (size_t f = 0; f < atlas.faces; ++f) {
    const glm::ivec2 org = atlas.patch_origin(f);
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) {
        const size_t ai = (static_cast<size_t>(org.y + y) * d.width + static_cast<size_t>(org.x + x)) * 3;
        parts.decoded_albedo[geometry.index(f, x, y)] = glm::vec3(rgb[ai], rgb[ai + 1], rgb[ai + 2]);
      }
  }
  parts.albedo_bytes = d.coded.size();
  return ok_status();
}

}  // namespace

Status assemble_fixed_parts(const Session& session, const CaptureGrid& grid, const Mesh& mesh, const TexelGeometry& geometry,
                            const EncodeOptions& o, const std::vector<bool>& face_unobserved,
                            const std::vector<glm::vec3>& albedo, const SpecularLobe& lobe,
                            const BlockTransform* transform, ContainerParts& parts) {
  const AtlasLayout& atlas = geometry.atlas;
  const int m = atlas.patch_size;
  container::ContainerContents& c = parts.contents;

  c.metadata.method = method_name(o.method);
  for (const SamplingAxis& a : session.axes) c.metadata.sampling_axes.push_back({a.name, a.unit, a.periodic, a.values});
  c.metadata.encoder = {{"storage", storage_name(o.storage)},
                        {"patch_size", o.patch_size},
                        {"wavelet", wavelet::wavelet_name(o.wavelet)},
                        {"levels", o.levels},
                        {"padding", wavelet::padding_name(o.padding)},
                        {"specular_model", specular_model_name(lobe.model)},
                        // The sampler settings decide which texel samples are
                        // valid; wtex-eval re-samples with the same ones.
                        // (min_cos_incidence: the diffuse fit's, for its albedo score.)
                        {"sampling", {{"min_cos_view", o.min_cos_view},
                                      {"depth_tolerance_px", o.depth_tolerance_px},
                                      {"min_cos_incidence", o.min_cos_incidence}}}};
  // Held-out encodes record which axis-0 samples they kept (holdout.h).
  if (o.holdout.enabled()) c.metadata.encoder["holdout"] = {{"every", o.holdout.every}, {"axis", 0}};
  c.metadata.provenance = {{"tool", "wtex-encode"}, {"session", session.dir.string()}};
  nlohmann::json lights = nlohmann::json::array();
  for (const PointLight& l : session.lights)
    lights.push_back({{"position", {l.position.x, l.position.y, l.position.z}},
                      {"frame", light_frame_name(l.frame)},
                      {"intensity", {l.intensity.x, l.intensity.y, l.intensity.z}},
                      {"falloff", light_falloff_name(l.falloff)}});
  // What a viewer needs to re-render the captured views (--view-index) and
  // to place lights: the calibrated camera and the light rig.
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
  // Grid point g (row-major over the sampling axes) was seen from view
  // grid[g].view with the listed lights on.
  nlohmann::json points = nlohmann::json::array();
  for (const GridPoint& g : grid.points) points.push_back({{"view", g.view}, {"lights", g.lights}});
  c.metadata.extra = {{"lights", lights}, {"camera", camera}, {"grid_points", points}};

  c.mesh = mesh_data(mesh, atlas);
  c.atlas.patch_size = static_cast<uint32_t>(m);
  c.atlas.width = static_cast<uint32_t>(atlas.width());
  c.atlas.height = static_cast<uint32_t>(atlas.height());
  for (size_t f = 0; f < atlas.faces; ++f) {
    const glm::ivec2 p = atlas.patch_origin(f);
    c.atlas.origins.push_back({static_cast<uint32_t>(p.x), static_cast<uint32_t>(p.y)});
    c.atlas.face_flags.push_back(face_unobserved[f] ? container::kFaceUnobserved : 0u);
  }

  parts.decoded_albedo = albedo;
  parts.decoded_lobe = lobe;
  parts.entry_encoding =
      o.storage == Storage::Compact ? container::EntryEncoding::Compact : container::EntryEncoding::QuantizedInt32;
  if (o.method != Method::ImageBased) {
    // Albedo atlas: unused half-patches mirror the used half (as the residual does).
    container::DiffuseParams d;
    d.width = c.atlas.width;
    d.height = c.atlas.height;
    d.channels = 3;
    float max_kd = 0;
    for (const glm::vec3& k : albedo) max_kd = std::max({max_kd, k.r, k.g, k.b});
    if (o.storage == Storage::Compact) {
      WTEX_TRY(code_albedo_compact(geometry, o, albedo, d, parts));
    } else {
      d.codec = container::DiffuseCodec::UInt8Scaled;
      d.scale = byte_scale(max_kd);
      d.quantized.assign(static_cast<size_t>(d.width) * d.height * 3, 0);
      for (size_t f = 0; f < atlas.faces; ++f) {
        const glm::ivec2 org = atlas.patch_origin(f);
        for (int y = 0; y < m; ++y)
          for (int x = 0; x < m; ++x) {
            const glm::ivec2 src = mirror_texel(x, y, m);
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
    c.diffuse = std::move(d);

    container::SpecularParams s;
    s.model = container_model(lobe.model);
    s.channels = 3;
    if (lobe.model != SpecularModel::None) {
      s.codec = container::SpecularCodec::Paper;
      s.ks_scale = byte_scale(std::max({lobe.ks.r, lobe.ks.g, lobe.ks.b}));
      for (int ch = 0; ch < 3; ++ch) {
        s.ks_quantized[ch] = to_byte(lobe.ks[ch], s.ks_scale);
        parts.decoded_lobe.ks[ch] = static_cast<float>(s.ks_quantized[ch]) * s.ks_scale;
      }
      s.sigma = lobe.sigma;
      if (lobe.model == SpecularModel::TorranceSparrowFull) s.fresnel_ior = lobe.eta;
    }
    c.specular = s;
  }

  if (transform) {
    std::vector<container::CoefficientBlock> empty(atlas.faces * 3);
    for (size_t i = 0; i < empty.size(); ++i) {
      empty[i].face = static_cast<uint32_t>(i / 3);
      empty[i].channel = static_cast<uint32_t>(i % 3);
    }
    WTEX_TRY(attach_coefficients(*transform, std::move(empty), parts));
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
