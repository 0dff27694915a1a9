#include "encoder/core/point_evaluation.h"

#include <cmath>
#include <sstream>

#include "common/container/container_reader.h"
#include "common/core/atomic_file.h"
#include "common/decode/block_decoder.h"
#include "common/decode/point_decoder.h"
#include "common/decode/view_interpolation.h"
#include "common/image/image_io.h"
#include "common/wavelet/sparse_selection.h"
#include "encoder/core/decoded_model.h"
#include "encoder/core/residual_blocks.h"
#include "encoder/core/texel_stream.h"

namespace wtex::encoder {

namespace fs = std::filesystem;

namespace {

// The residual of every face at the point, [face][channel] m×m ([x][y]).
using FaceResiduals = std::vector<std::array<std::vector<float>, 3>>;

struct PointPlace {
  std::vector<double> positions;
  std::vector<uint32_t> grid_indices;  // on_grid only
  bool on_grid = true;
};

Result<PointPlace> place_point(const std::vector<container::SamplingAxis>& axes, const AxisPositions& at,
                               const std::string& what) {
  PointPlace p;
  for (const auto& a : axes) p.positions.push_back(a.values.front());
  for (const auto& [name, value] : at) {
    size_t a = 0;
    while (a < axes.size() && axes[a].name != name) ++a;
    if (a == axes.size())
      return make_error(ErrorCode::InvalidArgument, what + ": --at names axis '" + name + "', which the container does not have");
    if (!std::isfinite(value)) return make_error(ErrorCode::InvalidArgument, "--at " + name + ": not a finite number");
    p.positions[a] = value;
  }
  for (size_t a = 0; a < axes.size(); ++a) {
    uint32_t index = 0;
    while (index < axes[a].values.size() && axes[a].values[index] != p.positions[a]) ++index;
    if (index == axes[a].values.size()) p.on_grid = false;
    p.grid_indices.push_back(index);
  }
  return p;
}

// O(entries) per face for separable blocks; otherwise whole blocks decoded
// and blended over the surrounding grid points.
Result<FaceResiduals> residuals_at(const container::ContainerView& v, const PointPlace& place, double budget,
                                   const std::string& what) {
  const size_t faces = v.atlas.face_count();
  const size_t m = v.atlas.patch_size;
  FaceResiduals out(faces);
  if (!v.coefficients) return out;  // no residual: model only
  const container::CoefficientsView& k = *v.coefficients;
  auto fail = [&](const Error& e) { return make_error(e.code(), what + ": " + e.detail()); };
  if (k.decomposition() == container::BlockDecomposition::Separable) {
    auto d = decode::PointDecoder::make(k);
    if (!d.ok()) return fail(d.error());
    auto rows = d->rows_at(v.metadata.sampling_axes, place.positions);
    if (!rows.ok()) return fail(rows.error());
    for (size_t b = 0; b < k.block_count(); ++b) {
      auto patch = d->decode(k, b, rows.value(), budget);
      if (!patch.ok()) return fail(patch.error());
      out[k.block(b).face][k.block(b).channel] = std::move(patch.value().storage());
    }
    return out;
  }
  auto d = decode::BlockDecoder::make(k);
  if (!d.ok()) return fail(d.error());
  auto weights = decode::interpolation_weights(v.metadata.sampling_axes, place.positions);
  if (!weights.ok()) return fail(weights.error());
  for (size_t b = 0; b < k.block_count(); ++b) {
    auto full = d->decode(k, b, budget);
    if (!full.ok()) return fail(full.error());
    const size_t grid = full->size() / (m * m);
    std::vector<float> patch(m * m, 0.0f);
    for (const decode::GridWeight& w : weights.value())
      for (size_t xy = 0; xy < m * m; ++xy) patch[xy] += w.weight * (*full)[xy * grid + w.flat_index];
    out[k.block(b).face][k.block(b).channel] = std::move(patch);
  }
  return out;
}

// The model at the point for every texel: a texel session at any point, an
// image session at its grid points (between them its camera is not known).
Result<std::vector<glm::vec3>> model_at_point(const SampledSession& s, const FittedModel& model, const PointPlace& place,
                                              const std::string& what) {
  std::vector<glm::vec3> out(s.geometry.position.size(), glm::vec3(0.0f));
  glm::vec3 centre;
  std::vector<LightSample> lights;
  if (s.session.kind == SessionKind::Texel) {
    auto p = texel_point(s.session, place.positions, what);
    if (!p.ok()) return p.error();
    centre = p->view_centre;
    lights = {p->light};
  } else {
    size_t g = 0;
    for (size_t a = 0; a < place.grid_indices.size(); ++a) g = g * s.grid.axis_sizes[a] + place.grid_indices[a];
    centre = s.setup.view_centres[s.grid.points[g].view];
    lights = s.setup.lights[g];
  }
  ObservationGeometry geo;
  for (size_t i = 0; i < out.size(); ++i) {
    if (!s.geometry.usable(i)) continue;
    observation_geometry(s.geometry.position[i], s.geometry.normal[i], centre, lights, nullptr, model.lobe.model,
                         model.lobe.eta, geo);
    out[i] = evaluate_reflection(model.albedo[i], model.lobe, geo);
  }
  return out;
}

// One atlas image of per-texel colours (unused texels take their mirror's).
ImageF atlas_image(const SampledSession& s, const std::function<glm::vec3(size_t face, int x, int y)>& colour) {
  const AtlasLayout& atlas = s.geometry.atlas;
  ImageF img(atlas.width(), atlas.height(), 3);
  for (size_t f = 0; f < atlas.faces; ++f) {
    const glm::ivec2 o = atlas.patch_origin(f);
    const int m = atlas.side(f);
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) {
        const glm::ivec2 src = atlas.source_texel(x, y, m);
        const glm::vec3 c = colour(f, src.x, src.y);
        for (int ch = 0; ch < 3; ++ch) img.at(o.x + x, o.y + y, ch) = c[ch];
      }
  }
  return img;
}

Status write_pair(const ImageF& img, const fs::path& dir, const std::string& stem, bool png) {
  WTEX_TRY(write_image(img, dir / (stem + ".exr"), 32, TransferFunction::Linear));
  if (!png) return ok_status();
  ImageF clean = img;
  for (float& v : clean.data) v = std::isfinite(v) ? v : 0.0f;  // the PNG codes [0, 1]; EXR keeps the rest
  return write_image(clean, dir / (stem + ".png"), 8, TransferFunction::Srgb);
}

}  // namespace

nlohmann::json PointEvaluation::to_json() const {
  nlohmann::json at = nlohmann::json::object();
  for (size_t a = 0; a < axes.size(); ++a) at[axes[a]] = positions[a];
  nlohmann::json j = {{"at", at}, {"on_grid", on_grid}, {"model_evaluated", model_evaluated}};
  if (on_grid) {
    j["grid_index"] = grid_index;
    j["values"] = values;
    j["psnr_db"] = std::isfinite(psnr_db) ? nlohmann::json(psnr_db) : nlohmann::json("inf");
  }
  return j;
}

Result<PointEvaluation> evaluate_at_point(const fs::path& container_path, const fs::path& session_dir,
                                          const PointRequest& request) {
  auto c = container::read_container(container_path);
  if (!c.ok()) return c.error();
  const container::ContainerView& v = c->view();
  const std::string what = container_path.string();
  WTEX_TRY(container::require_one_patch_side(v.atlas, what, "wtex-eval --at"));
  auto sampled = sample_session(session_dir, container_sampling(v), request.threads);
  if (!sampled.ok()) return sampled.error();
  const SampledSession& s = *sampled.value();
  if (s.geometry.atlas.faces != v.atlas.face_count() || s.grid.axis_sizes.size() != v.metadata.sampling_axes.size())
    return make_error(ErrorCode::InvalidData, what + ": not the session's object or sampling grid");
  auto place = place_point(v.metadata.sampling_axes, request.at, what);
  if (!place.ok()) return place.error();
  auto model = decode_model(v, s, what);
  if (!model.ok()) return model.error();
  auto residual = residuals_at(v, place.value(), request.budget, what);
  if (!residual.ok()) return residual.error();

  PointEvaluation r;
  for (const auto& a : v.metadata.sampling_axes) r.axes.push_back(a.name);
  r.positions = place->positions;
  r.on_grid = place->on_grid;
  r.model_evaluated = place->on_grid || s.session.kind == SessionKind::Texel;
  std::vector<glm::vec3> shaded(s.geometry.position.size(), glm::vec3(0.0f));
  if (r.model_evaluated) {
    auto mp = model_at_point(s, model.value(), place.value(), what);
    if (!mp.ok()) return mp.error();
    shaded = std::move(mp.value());
  }
  const AtlasLayout& atlas = s.geometry.atlas;
  auto residual_of = [&](size_t f, int x, int y) {
    const int m = atlas.side(f);
    glm::vec3 out(0.0f);
    for (int ch = 0; ch < 3; ++ch)
      if (!(*residual)[f][ch].empty()) out[ch] = (*residual)[f][ch][static_cast<size_t>(x) * m + y];
    return out;
  };
  auto decoded = [&](size_t f, int x, int y) { return shaded[s.geometry.index(f, x, y)] + residual_of(f, x, y); };
  std::vector<glm::vec3> input(s.geometry.position.size(), glm::vec3(0.0f));  // on the grid: the samples there
  if (r.on_grid) {
    size_t g = 0;
    for (size_t a = 0; a < place->grid_indices.size(); ++a) g = g * s.grid.axis_sizes[a] + place->grid_indices[a];
    r.grid_index = g;
    double err = 0;
    for (size_t f = 0; f < s.samples().face_count(); ++f)
      WTEX_TRY(s.samples().visit(f, [&](const CachedSample& cs) {
        if (cs.grid != g) return;
        input[atlas.first_texel(f) + cs.texel] = cs.total();
        const uint32_t m = static_cast<uint32_t>(atlas.side(f));
        const glm::vec3 d = decoded(f, static_cast<int>(cs.texel % m), static_cast<int>(cs.texel / m)) - cs.total();
        err += glm::dot(glm::dvec3(d), glm::dvec3(d));
        r.values += 3;
      }));
    r.psnr_db = wavelet::psnr_db(err, 1.0, r.values);
  }
  if (!request.images_dir.empty()) {
    std::error_code ec;
    fs::create_directories(request.images_dir, ec);
    if (ec) return make_error(ErrorCode::Io, request.images_dir.string() + ": cannot create: " + ec.message());
    WTEX_TRY(write_pair(atlas_image(s, decoded), request.images_dir, "decoded", true));
    WTEX_TRY(write_pair(atlas_image(s, residual_of), request.images_dir, "residual", false));
    auto texel_image = [&](const std::vector<glm::vec3>& per_texel) {
      return atlas_image(s, [&](size_t f, int x, int y) { return per_texel[s.geometry.index(f, x, y)]; });
    };
    if (r.model_evaluated) WTEX_TRY(write_pair(texel_image(shaded), request.images_dir, "model", true));
    if (r.on_grid) WTEX_TRY(write_pair(texel_image(input), request.images_dir, "input", true));
  }
  return r;
}

}  // namespace wtex::encoder
