// Loading a session folder and its images.
#include <cmath>
#include <string>
#include <system_error>

#include "common/core/atomic_file.h"
#include "common/image/exr_io.h"
#include "common/mesh/gltf_io.h"
#include "common/session/session_io.h"

namespace wtex {

namespace fs = std::filesystem;

namespace {

std::string json_name(const fs::path& dir) { return (dir / kSessionFileName).string(); }

std::string entry_name(const Session& s, const std::string& field, size_t i, const std::string& file) {
  return json_name(s.dir) + ": " + field + "[" + std::to_string(i) + "] ('" + file + "')";
}

// Decodes one session image, checks it against the camera and normalises it
// by its exposure. `what` names the entry in messages.
Result<ImageF> load_checked(const Session& s, const ImageEntry& e, const std::string& file,
                            const std::string& what) {
  const fs::path path = session_file_path(s, file);
  Result<ImageF> image = make_error(ErrorCode::Io, "unreachable");
  if (e.format == ImageFileFormat::Png) {
    PngInfo info;
    image = read_png(path, e.transfer, &info);
    if (image && info.bit_depth != e.bit_depth)
      return make_error(ErrorCode::InvalidData, what + ": the file is " +
                                                    std::to_string(info.bit_depth) +
                                                    "-bit but bit_depth says " +
                                                    std::to_string(e.bit_depth));
  } else {
    image = read_exr(path);
  }
  if (!image) return make_error(image.error().code(), what + ": " + image.error().detail());
  if (s.camera) {
    const Intrinsics& k = s.camera->intrinsics;
    if (image->width != k.width || image->height != k.height)
      return make_error(ErrorCode::InvalidData,
                        what + ": size " + std::to_string(image->width) + "x" +
                            std::to_string(image->height) + " differs from the camera's " +
                            std::to_string(k.width) + "x" + std::to_string(k.height));
  }
  // Validation guarantees exposure > 0 and finite, so the division is safe;
  // re-check because a caller may pass a hand-built Session.
  if (!(e.exposure > 0) || !std::isfinite(e.exposure))
    return make_error(ErrorCode::InvalidData, what + ": exposure must be finite and > 0");
  const float scale = static_cast<float>(1.0 / e.exposure);
  // Alpha (channel 2 of YA, 3 of RGBA) is coverage, not light: not scaled.
  const int colour = image->channels == 2 || image->channels == 4 ? image->channels - 1 : image->channels;
  for (size_t p = 0; p < image->pixel_count(); ++p)
    for (int c = 0; c < colour; ++c)
      image->data[p * static_cast<size_t>(image->channels) + static_cast<size_t>(c)] *= scale;
  WTEX_TRY(check_image_finite(*image, what + " after exposure normalisation"));
  return image;
}

}  // namespace

fs::path session_file_path(const Session& session, const std::string& relative) {
  return session.dir / fs::path(relative);
}

Result<Session> load_session(const fs::path& dir) {
  const std::string what = json_name(dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return make_error(ErrorCode::NotFound, dir.string() + ": no such session folder");
  if (!fs::is_regular_file(dir / kSessionFileName, ec))
    return make_error(ErrorCode::NotFound, what + ": no such file");
  auto text = read_file(dir / kSessionFileName, kMaxSessionJsonBytes);
  if (!text) return text.error();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for numbers beyond double (1e400)
    return make_error(ErrorCode::InvalidData, what + ": not valid JSON: " + e.what());
  }
  auto session = session_from_json(j, what);
  if (!session) return session.error();
  WTEX_TRY(validate_session(*session, dir, what));
  session->dir = dir;
  return session;
}

Result<ImageF> load_session_image(const Session& s, size_t i) {
  if (i >= s.images.size())
    return make_error(ErrorCode::OutOfBounds, json_name(s.dir) + ": image " + std::to_string(i) +
                                                  " is out of range (" +
                                                  std::to_string(s.images.size()) + " images)");
  const ImageEntry& e = s.images[i];
  return load_checked(s, e, e.file, entry_name(s, "images", i, e.file));
}

Result<ImageF> load_session_noise_free_image(const Session& s, size_t i) {
  if (!s.ground_truth || i >= s.ground_truth->noise_free_images.size() || i >= s.images.size())
    return make_error(ErrorCode::NotFound, json_name(s.dir) + ": ground_truth.noise_free_images[" +
                                               std::to_string(i) + "] does not exist");
  // Same exposure as the measured image, but always float EXR.
  ImageEntry e = s.images[i];
  e.format = ImageFileFormat::Exr;
  e.bit_depth = 32;
  e.transfer = TransferFunction::Linear;
  const std::string& file = s.ground_truth->noise_free_images[i];
  return load_checked(s, e, file, entry_name(s, "ground_truth.noise_free_images", i, file));
}

Result<ImageF> load_session_albedo(const Session& s) {
  if (!s.ground_truth || s.ground_truth->albedo_file.empty())
    return make_error(ErrorCode::NotFound, json_name(s.dir) + ": ground_truth.albedo is not given");
  auto image = read_exr(session_file_path(s, s.ground_truth->albedo_file));
  if (!image)
    return make_error(image.error().code(),
                      json_name(s.dir) + ": ground_truth.albedo: " + image.error().detail());
  return image;
}

Result<Mesh> load_session_mesh(const Session& s) {
  if (s.mesh_file.empty())
    return make_error(ErrorCode::NotFound, json_name(s.dir) + ": mesh: the session has no mesh");
  auto mesh = load_gltf(session_file_path(s, s.mesh_file));
  if (!mesh)
    return make_error(mesh.error().code(), json_name(s.dir) + ": mesh: " + mesh.error().detail());
  return mesh;
}

}  // namespace wtex
