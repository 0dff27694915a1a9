// Semantic validation of a Session: value ranges, cross references, grid
// coverage and the presence of every referenced file. Errors name the file
// (`what`) and the field path.
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <system_error>
#include <tuple>

#include "common/json/fields.h"
#include "common/tensor/npy.h"
#include "common/session/session_io.h"

namespace wtex {

namespace fs = std::filesystem;
using json_fields::join;

namespace {

std::string at(const std::string& path, size_t i) { return json_fields::index(path, i); }

// The errors of one session file, in the readers' message shape
// "<what>: <field path>: <problem>".
class FieldErrors {
 public:
  explicit FieldErrors(const std::string& what) : what_(what) {}
  Error error(ErrorCode code, const std::string& path, const std::string& problem) const {
    return json_fields::field_error(code, what_, path, problem);
  }

 private:
  const std::string& what_;
};

// Tolerance for "this 3x3 block is a rotation": poses are rigid, and 1e-6
// leaves room for matrices printed with ~7 significant digits.
constexpr double kRigidTolerance = 1e-6;

Status check_relative_file(const FieldErrors& r, const fs::path& dir, const std::string& rel,
                           const std::string& path) {
  if (rel.empty()) return r.error(ErrorCode::InvalidData, path, "file name is empty");
  const fs::path p(rel);
  if (p.is_absolute())
    return r.error(ErrorCode::InvalidData, path, "'" + rel + "' must be relative to the session folder");
  for (const fs::path& part : p)
    if (part == "..")
      return r.error(ErrorCode::InvalidData, path, "'" + rel + "' must not leave the session folder");
  std::error_code ec;
  if (!fs::is_regular_file(dir / p, ec))
    return r.error(ErrorCode::NotFound, path, "no such file '" + rel + "'");
  return ok_status();
}

Status check_rigid(const FieldErrors& r, const glm::dmat4& m, const std::string& path) {
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row)
      if (!std::isfinite(m[c][row])) return r.error(ErrorCode::InvalidData, path, "non-finite entry");
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
    return r.error(ErrorCode::InvalidData, path, "last row must be [0, 0, 0, 1]");
  const glm::dmat3 rot(m);
  const glm::dmat3 should_be_identity = glm::transpose(rot) * rot;
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row)
      if (std::abs(should_be_identity[c][row] - (c == row ? 1.0 : 0.0)) > kRigidTolerance)
        return r.error(ErrorCode::InvalidData, path,
                       "the upper 3x3 block is not a rotation (object-to-camera poses are rigid)");
  if (glm::determinant(rot) < 0)
    return r.error(ErrorCode::InvalidData, path, "the rotation is a reflection (determinant < 0)");
  return ok_status();
}

Status check_camera(const FieldErrors& r, const Camera& cam) {
  const Intrinsics& k = cam.intrinsics;
  const std::string ip = "camera.intrinsics";
  if (!(k.fx > 0) || !std::isfinite(k.fx)) return r.error(ErrorCode::InvalidData, ip + ".fx", "must be > 0");
  if (!(k.fy > 0) || !std::isfinite(k.fy)) return r.error(ErrorCode::InvalidData, ip + ".fy", "must be > 0");
  if (!std::isfinite(k.cx)) return r.error(ErrorCode::InvalidData, ip + ".cx", "must be finite");
  if (!std::isfinite(k.cy)) return r.error(ErrorCode::InvalidData, ip + ".cy", "must be finite");
  if (k.width < 1 || k.width > kMaxImageDimension)
    return r.error(ErrorCode::InvalidData, ip + ".width",
                   "must be 1.." + std::to_string(kMaxImageDimension));
  if (k.height < 1 || k.height > kMaxImageDimension)
    return r.error(ErrorCode::InvalidData, ip + ".height",
                   "must be 1.." + std::to_string(kMaxImageDimension));
  if (cam.turntable) {
    if (!cam.poses.empty())
      return r.error(ErrorCode::InvalidData, "camera", "give either poses or a turntable, not both");
    const Turntable& t = *cam.turntable;
    const double len2 = glm::dot(t.axis, t.axis);
    if (!(len2 > 1e-24) || !std::isfinite(len2))
      return r.error(ErrorCode::InvalidData, "camera.turntable.axis", "must be a finite non-zero vector");
    if (!std::isfinite(t.centre.x) || !std::isfinite(t.centre.y) || !std::isfinite(t.centre.z))
      return r.error(ErrorCode::InvalidData, "camera.turntable.centre", "must be finite");
    WTEX_TRY(check_rigid(r, t.base_pose, "camera.turntable.base_pose"));
    if (t.angles_deg.empty())
      return r.error(ErrorCode::InvalidData, "camera.turntable.angles_deg", "needs at least one view");
    for (size_t i = 0; i < t.angles_deg.size(); ++i)
      if (!std::isfinite(t.angles_deg[i]))
        return r.error(ErrorCode::InvalidData, at("camera.turntable.angles_deg", i), "must be finite");
  } else {
    if (cam.poses.empty()) return r.error(ErrorCode::InvalidData, "camera.poses", "needs at least one view");
    for (size_t i = 0; i < cam.poses.size(); ++i)
      WTEX_TRY(check_rigid(r, cam.poses[i], at("camera.poses", i)));
  }
  return ok_status();
}

// The grid is the product of the axes: each has >= 2 finite values (one
// value is a constant of the capture, not an axis to sample), the rank fits
// the tensors built from it, and the point count fits a 32-bit index.
Status check_axes(const FieldErrors& r, const Session& s) {
  if (s.axes.empty()) return r.error(ErrorCode::InvalidData, "axes", "at least one sampling axis is required");
  const bool texel = s.kind == SessionKind::Texel;
  const size_t max_axes = texel ? kMaxTexelSessionAxes : kMaxImageSessionAxes;
  if (s.axes.size() > max_axes)
    return r.error(ErrorCode::LimitExceeded, "axes",
                   std::to_string(s.axes.size()) + " sampling axes; " + session_kind_name(s.kind) +
                       " sessions have at most " + std::to_string(max_axes) +
                       (texel ? " (the .npy tensor (axes..., polarizer, height, width, channels) has rank <= 8)"
                              : " (a patch's samples form the tensor (x, y, axes...) of rank <= 8)"));
  std::set<std::string> names;
  uint64_t points = 1;
  for (size_t a = 0; a < s.axes.size(); ++a) {
    const SamplingAxis& ax = s.axes[a];
    const std::string p = at("axes", a);
    if (ax.name.empty()) return r.error(ErrorCode::InvalidData, join(p, "name"), "must not be empty");
    if (!names.insert(ax.name).second)
      return r.error(ErrorCode::InvalidData, join(p, "name"), "duplicate axis name '" + ax.name + "'");
    if (ax.values.size() < 2)
      return r.error(ErrorCode::InvalidData, join(p, "values"),
                     "axis '" + ax.name + "' has " + std::to_string(ax.values.size()) +
                         " value(s); a sampling axis needs at least 2 (leave a constant out of the axes)");
    for (size_t i = 0; i < ax.values.size(); ++i)
      if (!std::isfinite(ax.values[i]))
        return r.error(ErrorCode::InvalidData, at(join(p, "values"), i), "must be finite");
    // points >= 1 and sizes >= 2, so the division is defined and the running
    // product stays <= 2^32 (no overflow of 64 bits).
    if (ax.values.size() > kMaxGridPoints / points)
      return r.error(ErrorCode::LimitExceeded, "axes",
                     "axes[0.." + std::to_string(a) + "] span more than 2^32 grid points (a grid point's flat "
                     "index is 32-bit in the container and the runtime)");
    points *= ax.values.size();
  }
  return ok_status();
}

Status check_lights(const FieldErrors& r, const Session& s) {
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const PointLight& l = s.lights[i];
    const std::string p = at("lights", i);
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(l.position[c]))
        return r.error(ErrorCode::InvalidData, join(p, "position"), "must be finite");
      if (!std::isfinite(l.intensity[c]) || l.intensity[c] < 0)
        return r.error(ErrorCode::InvalidData, join(p, "intensity"), "must be finite and >= 0");
    }
  }
  return ok_status();
}

Status check_image_entry(const FieldErrors& r, const Session& s, const ImageEntry& e,
                         const std::string& p) {
  if (e.indices.size() != s.axes.size())
    return r.error(ErrorCode::InvalidData, join(p, "indices"),
                   "has " + std::to_string(e.indices.size()) + " values for " +
                       std::to_string(s.axes.size()) + " axes");
  for (size_t a = 0; a < e.indices.size(); ++a)
    if (e.indices[a] < 0 || static_cast<size_t>(e.indices[a]) >= s.axes[a].values.size())
      return r.error(ErrorCode::OutOfBounds, at(join(p, "indices"), a),
                     "index " + std::to_string(e.indices[a]) + " is out of range for axis '" +
                         s.axes[a].name + "' (" + std::to_string(s.axes[a].values.size()) +
                         " values)");
  if (!std::isfinite(e.polarizer_deg))
    return r.error(ErrorCode::InvalidData, join(p, "polarizer_deg"), "must be finite");
  if (!(e.exposure > 0) || !std::isfinite(e.exposure))
    return r.error(ErrorCode::InvalidData, join(p, "exposure"), "must be finite and > 0");
  const size_t views = s.camera ? view_count(*s.camera) : 0;
  if (e.view < 0 || static_cast<size_t>(e.view) >= views)
    return r.error(ErrorCode::OutOfBounds, join(p, "view"),
                   "view " + std::to_string(e.view) + " is out of range (" +
                       std::to_string(views) + " camera views)");
  std::set<int> seen;
  for (size_t i = 0; i < e.lights.size(); ++i) {
    if (e.lights[i] < 0 || static_cast<size_t>(e.lights[i]) >= s.lights.size())
      return r.error(ErrorCode::OutOfBounds, at(join(p, "lights"), i),
                     "light " + std::to_string(e.lights[i]) + " is out of range (" +
                         std::to_string(s.lights.size()) + " lights)");
    if (!seen.insert(e.lights[i]).second)
      return r.error(ErrorCode::InvalidData, at(join(p, "lights"), i), "light listed twice");
  }
  auto format = image_format_from_path(e.file);
  if (!format || *format != e.format)
    return r.error(ErrorCode::InvalidData, join(p, "file"),
                   "'" + e.file + "' does not end in the extension of its format (.exr or .png)");
  if (e.format == ImageFileFormat::Exr) {
    if (e.bit_depth != 32)
      return r.error(ErrorCode::InvalidData, join(p, "bit_depth"), "EXR images are float32: must be 32");
    if (e.transfer != TransferFunction::Linear)
      return r.error(ErrorCode::InvalidData, join(p, "transfer"), "EXR images are linear");
  } else if (e.bit_depth != 8 && e.bit_depth != 16) {
    return r.error(ErrorCode::InvalidData, join(p, "bit_depth"), "PNG images must be 8 or 16 bit");
  }
  return ok_status();
}

// "(turntable_deg[1], light_index[0])": a grid point by its index tuple.
std::string tuple_name(const Session& s, const std::vector<size_t>& idx) {
  std::string out;
  for (size_t a = 0; a < s.axes.size(); ++a)
    out += (a ? ", " : "") + s.axes[a].name + "[" + std::to_string(idx[a]) + "]";
  return "(" + out + ")";
}

// The index tuple of a flat grid index (last axis fastest; sizes >= 2).
std::vector<size_t> grid_tuple(const Session& s, size_t flat) {
  std::vector<size_t> idx(s.axes.size());
  for (size_t a = s.axes.size(); a-- > 0;) {
    idx[a] = flat % s.axes[a].values.size();
    flat /= s.axes[a].values.size();
  }
  return idx;
}

// Every grid point must be one measurement configuration (same view and
// lights for all its images) seen through >= 2 distinct polarizer angles,
// and no (point, polarizer, exposure) may repeat.
Status check_grid(const FieldErrors& r, const Session& s) {
  struct Point {
    size_t first_image;
    std::set<double> polarizers;
    std::map<std::pair<double, double>, size_t> shots;  // (polarizer, exposure) -> image
  };
  std::map<size_t, Point> points;
  for (size_t i = 0; i < s.images.size(); ++i) {
    const ImageEntry& e = s.images[i];
    const size_t g = grid_point_index(s, e.indices);
    auto [it, fresh] = points.try_emplace(g, Point{i, {}, {}});
    Point& pt = it->second;
    if (!fresh) {
      const ImageEntry& first = s.images[pt.first_image];
      if (first.view != e.view)
        return r.error(ErrorCode::InvalidData, join(at("images", i), "view"),
                       "view " + std::to_string(e.view) + " differs from view " +
                           std::to_string(first.view) + " of images[" +
                           std::to_string(pt.first_image) + "] at the same grid point");
      if (std::set<int>(first.lights.begin(), first.lights.end()) !=
          std::set<int>(e.lights.begin(), e.lights.end()))
        return r.error(ErrorCode::InvalidData, join(at("images", i), "lights"),
                       "differs from the lights of images[" + std::to_string(pt.first_image) +
                           "] at the same grid point");
    }
    auto [shot, unique] = pt.shots.try_emplace({e.polarizer_deg, e.exposure}, i);
    if (!unique)
      return r.error(ErrorCode::InvalidData, at("images", i),
                     "duplicates an earlier image: images[" + std::to_string(shot->second) +
                         "] has the same index tuple " + tuple_name(s, grid_tuple(s, g)) +
                         ", polarizer angle and exposure");
    pt.polarizers.insert(e.polarizer_deg);
  }
  const size_t total = grid_point_count(s);
  if (points.size() != total) {
    size_t missing = 0;  // the first grid point without images
    while (points.count(missing)) ++missing;
    return r.error(ErrorCode::InvalidData, "images",
                   std::to_string(s.images.size()) + " images cover " +
                       std::to_string(points.size()) + " of the " + std::to_string(total) +
                       " grid points; no image at " + tuple_name(s, grid_tuple(s, missing)));
  }
  for (const auto& [g, pt] : points)
    if (pt.polarizers.size() < 2)
      return r.error(ErrorCode::InvalidData, at("images", pt.first_image),
                     "its grid point has " + std::to_string(pt.polarizers.size()) +
                         " distinct polarizer angle(s); at least 2 are required");
  return ok_status();
}

// The .npy header must agree with what session.json declares, and the file
// must hold exactly the data the header implies (no truncation).
Status check_npy_header_matches(const FieldErrors& r, const fs::path& file, const TexelData& t) {
  const NpyLimits limits;
  std::ifstream in(file, std::ios::binary);
  if (!in) return r.error(ErrorCode::Io, "texel.file", "cannot open '" + t.file + "'");
  std::string head(static_cast<size_t>(limits.max_header_bytes) + 16, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  auto header = parse_npy_header(head, file.string(), limits);
  if (!header) return r.error(header.error().code(), "texel.file", header.error().detail());
  if (header->dtype != DType::Float32)
    return r.error(ErrorCode::InvalidData, "texel.dtype",
                   std::string("declared '<f4' but the file holds ") + dtype_name(header->dtype));
  bool same = header->shape.size() == t.shape.size();
  for (size_t i = 0; same && i < t.shape.size(); ++i)
    same = static_cast<long long>(header->shape[i]) == t.shape[i];
  if (!same)
    return r.error(ErrorCode::InvalidData, "texel.shape",
                   "differs from the file's shape " + shape_to_string(header->shape));
  auto count = checked_element_count(header->shape, limits.max_data_bytes / 4, file.string());
  if (!count) return r.error(count.error().code(), "texel.file", count.error().detail());
  std::error_code ec;
  const uint64_t size = fs::file_size(file, ec);
  if (ec || size != header->data_offset + *count * 4)
    return r.error(ErrorCode::Truncated, "texel.file",
                   "'" + t.file + "' holds " + std::to_string(size) + " bytes; its header implies " +
                       std::to_string(header->data_offset + *count * 4));
  return ok_status();
}

Status check_texel(const FieldErrors& r, const Session& s, const fs::path& dir) {
  const TexelData& t = *s.texel;
  WTEX_TRY(check_relative_file(r, dir, t.file, "texel.file"));
  if (fs::path(t.file).extension() != ".npy")
    return r.error(ErrorCode::InvalidData, "texel.file", "'" + t.file + "' must be a .npy file");
  if (t.dtype != "<f4")
    return r.error(ErrorCode::Unsupported, "texel.dtype",
                   "'" + t.dtype + "' (only little-endian float32 '<f4' is accepted)");
  const size_t rank = s.axes.size() + 4;
  if (t.shape.size() != rank)
    return r.error(ErrorCode::InvalidData, "texel.shape",
                   "has " + std::to_string(t.shape.size()) + " dimensions; expected " +
                       std::to_string(rank) + " (axes..., polarizer, height, width, channels)");
  for (size_t a = 0; a < s.axes.size(); ++a)
    if (t.shape[a] != static_cast<long long>(s.axes[a].values.size()))
      return r.error(ErrorCode::InvalidData, at("texel.shape", a),
                     std::to_string(t.shape[a]) + " differs from the " +
                         std::to_string(s.axes[a].values.size()) + " values of axis '" +
                         s.axes[a].name + "'");
  const size_t n = s.axes.size();
  if (t.shape[n] != static_cast<long long>(t.polarizer_deg.size()))
    return r.error(ErrorCode::InvalidData, at("texel.shape", n),
                   "polarizer dimension " + std::to_string(t.shape[n]) + " differs from the " +
                       std::to_string(t.polarizer_deg.size()) + " angles in texel.polarizer_deg");
  for (size_t i = 0; i < t.polarizer_deg.size(); ++i)
    if (!std::isfinite(t.polarizer_deg[i]))
      return r.error(ErrorCode::InvalidData, at("texel.polarizer_deg", i), "must be finite");
  if (std::set<double>(t.polarizer_deg.begin(), t.polarizer_deg.end()).size() < 2)
    return r.error(ErrorCode::InvalidData, "texel.polarizer_deg",
                   "at least 2 distinct polarizer angles are required");
  if (t.shape[n + 1] < 1 || t.shape[n + 1] > kMaxImageDimension)
    return r.error(ErrorCode::InvalidData, at("texel.shape", n + 1), "height out of range");
  if (t.shape[n + 2] < 1 || t.shape[n + 2] > kMaxImageDimension)
    return r.error(ErrorCode::InvalidData, at("texel.shape", n + 2), "width out of range");
  if (t.shape[n + 3] < 1 || t.shape[n + 3] > kMaxImageChannels)
    return r.error(ErrorCode::InvalidData, at("texel.shape", n + 3), "channels must be 1..4");
  return check_npy_header_matches(r, dir / t.file, t);
}

Status check_ground_truth(const FieldErrors& r, const Session& s, const fs::path& dir) {
  const GroundTruth& g = *s.ground_truth;
  if (!g.albedo_file.empty()) {
    WTEX_TRY(check_relative_file(r, dir, g.albedo_file, "ground_truth.albedo"));
    auto f = image_format_from_path(g.albedo_file);
    if (!f || *f != ImageFileFormat::Exr)
      return r.error(ErrorCode::InvalidData, "ground_truth.albedo", "must be an .exr file");
  }
  if (g.specular) {
    if (g.specular->model.empty())
      return r.error(ErrorCode::InvalidData, "ground_truth.specular.model", "must not be empty");
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(g.specular->ks[c]) || g.specular->ks[c] < 0)
        return r.error(ErrorCode::InvalidData, "ground_truth.specular.ks", "must be finite and >= 0");
    if (!std::isfinite(g.specular->sigma) || g.specular->sigma < 0)
      return r.error(ErrorCode::InvalidData, "ground_truth.specular.sigma", "must be finite and >= 0");
    if (!g.specular->parameters.is_object())
      return r.error(ErrorCode::InvalidData, "ground_truth.specular.parameters", "must be an object");
  }
  if (!g.noise_free_images.empty()) {
    if (g.noise_free_images.size() != s.images.size())
      return r.error(ErrorCode::InvalidData, "ground_truth.noise_free_images",
                     "has " + std::to_string(g.noise_free_images.size()) + " files for " +
                         std::to_string(s.images.size()) + " images");
    for (size_t i = 0; i < g.noise_free_images.size(); ++i) {
      const std::string p = at("ground_truth.noise_free_images", i);
      WTEX_TRY(check_relative_file(r, dir, g.noise_free_images[i], p));
      auto f = image_format_from_path(g.noise_free_images[i]);
      if (!f || *f != ImageFileFormat::Exr) return r.error(ErrorCode::InvalidData, p, "must be an .exr file");
    }
  }
  return ok_status();
}

}  // namespace

Status validate_session(const Session& s, const fs::path& dir, const std::string& what) {
  const FieldErrors r(what);
  const bool image_kind = s.kind == SessionKind::Image;
  WTEX_TRY(check_axes(r, s));
  WTEX_TRY(check_lights(r, s));
  if (image_kind) {
    if (s.mesh_file.empty()) return r.error(ErrorCode::NotFound, "mesh", "required for image sessions");
    if (!s.camera) return r.error(ErrorCode::NotFound, "camera", "required for image sessions");
    if (s.texel) return r.error(ErrorCode::InvalidData, "texel", "only allowed in texel sessions");
    if (s.images.empty()) return r.error(ErrorCode::InvalidData, "images", "an image session needs images");
  } else {
    if (!s.texel) return r.error(ErrorCode::NotFound, "texel", "required for texel sessions");
    if (!s.images.empty())
      return r.error(ErrorCode::InvalidData, "images", "texel sessions keep their data in texel.file");
  }
  if (!s.mesh_file.empty()) {
    WTEX_TRY(check_relative_file(r, dir, s.mesh_file, "mesh"));
    const std::string ext = fs::path(s.mesh_file).extension().string();
    if (ext != ".gltf" && ext != ".glb")
      return r.error(ErrorCode::InvalidData, "mesh", "'" + s.mesh_file + "' must be a .gltf or .glb file");
  }
  if (s.camera) WTEX_TRY(check_camera(r, *s.camera));
  for (size_t i = 0; i < s.images.size(); ++i) {
    WTEX_TRY(check_image_entry(r, s, s.images[i], at("images", i)));
    WTEX_TRY(check_relative_file(r, dir, s.images[i].file, join(at("images", i), "file")));
  }
  if (image_kind) WTEX_TRY(check_grid(r, s));
  if (s.texel) WTEX_TRY(check_texel(r, s, dir));
  if (s.ground_truth) WTEX_TRY(check_ground_truth(r, s, dir));
  return ok_status();
}

}  // namespace wtex
