// Reading and writing capture sessions (docs/session.md). Every error names
// the file and the JSON field, e.g.
//   "<dir>/session.json: images[3].file: no such file 'view_03_pol090.exr'".
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/result.h"
#include "common/image/exr_io.h"
#include "common/image/image.h"
#include "common/mesh/mesh.h"
#include "common/session/session.h"

namespace wtex {

// Largest session.json accepted.
inline constexpr uint64_t kMaxSessionJsonBytes = 64ull << 20;

// Parses and validates <dir>/session.json: schema name/version, field types,
// index ranges, grid coverage (every grid point has >= 2 distinct polarizer
// angles), referenced files exist inside the folder. Images are not decoded.
Result<Session> load_session(const std::filesystem::path& dir);

// Validation only (used by load_session after parsing and by the writer
// before committing). `dir` is where referenced files must exist; `what`
// prefixes error messages (normally "<dir>/session.json").
Status validate_session(const Session& session, const std::filesystem::path& dir,
                        const std::string& what);

// JSON form of a session (what write_session stores). No validation.
nlohmann::json session_to_json(const Session& session);
// Parses JSON into a Session with field-level errors prefixed by `what`;
// checks types and value ranges but not files or the grid.
Result<Session> session_from_json(const nlohmann::json& json, const std::string& what);

// Loads image entry i of a loaded session as linear float: decodes the PNG
// transfer function, checks finiteness, checks that the size matches the
// camera intrinsics, then divides by the entry's exposure.
Result<ImageF> load_session_image(const Session& session, size_t i);
// Same for ground_truth.noise_free_images[i] (exposure-normalised likewise).
Result<ImageF> load_session_noise_free_image(const Session& session, size_t i);
// The ground-truth albedo map (EXR), if the session declares one.
Result<ImageF> load_session_albedo(const Session& session);
// The session's mesh through the validating glTF adapter.
Result<Mesh> load_session_mesh(const Session& session);
// Absolute path of a file named in the session (session.dir / relative).
std::filesystem::path session_file_path(const Session& session, const std::string& relative);

// Builds a session folder crash-safely: everything goes into a hidden
// temporary sibling folder "<parent>/.<name>.partial-<pid>", and finish()
// writes session.json and renames the folder into place. If finish() is not
// reached (error, exception, crash of the caller's logic), the destructor
// removes the temporary folder, so no partial session is ever visible at the
// target path.
class SessionWriter {
 public:
  struct Options {
    // Replace an existing target folder, but only if it is empty or holds a
    // session.json (never an unrelated folder). Otherwise an existing target
    // is an error.
    bool overwrite = false;
    // EXR compression of the exposures written by add_image. None by
    // default: measured images are noisy and do not compress (see
    // ExrCompression). write_image_file always uses Zip.
    ExrCompression image_compression = ExrCompression::None;
  };

  // Creates the temporary folder. Fails (InvalidArgument) if the target
  // exists and may not be replaced, or (Io) if the parent cannot be written.
  static Result<SessionWriter> begin(const std::filesystem::path& target_dir,
                                     const Options& options);
  static Result<SessionWriter> begin(const std::filesystem::path& target_dir) {
    return begin(target_dir, Options{});
  }

  SessionWriter(SessionWriter&& other) noexcept;
  SessionWriter& operator=(SessionWriter&& other) noexcept;
  SessionWriter(const SessionWriter&) = delete;
  SessionWriter& operator=(const SessionWriter&) = delete;
  ~SessionWriter();  // removes the temporary folder unless finish() succeeded

  const std::filesystem::path& temp_dir() const { return temp_dir_; }
  const std::filesystem::path& target_dir() const { return target_dir_; }
  // temp_dir / relative, creating parent folders; InvalidArgument for
  // absolute paths or paths with "..".
  Result<std::filesystem::path> path_for(const std::string& relative);

  // Writes `image` to entry.file in entry.format / bit_depth / transfer, as
  // given (the caller has already applied exposure, saturation, noise).
  // Atomic per file.
  Status add_image(const ImageEntry& entry, const ImageF& image);
  // Writes any EXR/PNG file (ground truth, noise-free images) atomically.
  Status write_image_file(const std::string& relative, const ImageF& image, int bit_depth = 32,
                          TransferFunction tf = TransferFunction::Linear);
  // Writes the mesh as a self-contained .gltf at `relative`.
  Status write_mesh(const std::string& relative, const Mesh& mesh);

  // Validates `session` against the files in the temporary folder, writes
  // session.json, renames the folder to the target. After success the
  // writer is spent.
  Status finish(const Session& session);

 private:
  SessionWriter(std::filesystem::path target, std::filesystem::path temp, const Options& options);
  void discard();

  std::filesystem::path target_dir_;
  std::filesystem::path temp_dir_;
  bool overwrite_ = false;
  ExrCompression image_compression_ = ExrCompression::None;
  bool finished_ = false;
  // (width, height) of every image written, by relative path. add_image runs
  // on several threads at once (wtex-simulate writes a shot's images in
  // parallel), so inserts take the mutex; the moves need none (not in flight).
  std::map<std::string, std::pair<int, int>> image_sizes_;
  std::mutex image_sizes_mutex_;
};

// One-shot form: writes the mesh to session.mesh_file (image sessions), each
// images[i] to session.images[i], then finishes. images.size() must equal
// session.images.size() (InvalidArgument otherwise).
Status write_session(const Session& session, const std::filesystem::path& dir, const Mesh* mesh,
                     const std::vector<ImageF>& images,
                     const SessionWriter::Options& options = {});

}  // namespace wtex
