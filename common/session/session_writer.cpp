// SessionWriter: build a session in a hidden sibling folder, then rename it
// into place, so the target path only ever holds a complete session.
#include <fcntl.h>  // AT_FDCWD
#include <signal.h>
#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc >= 2.28)
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <map>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "common/core/atomic_file.h"
#include "common/mesh/gltf_io.h"
#include "common/session/session_io.h"

namespace wtex {

namespace fs = std::filesystem;

namespace {

// Distinguishes writers of one process, so two writers never share a folder.
std::atomic<unsigned> g_writer_serial{0};

fs::path normalised_target(const fs::path& target) {
  fs::path p = fs::absolute(target).lexically_normal();
  // "out/" normalises to "out/" with an empty filename; drop the slash.
  if (p.filename().empty()) p = p.parent_path();
  return p;
}

// May `dir` be replaced? Only an empty folder or one holding a session.
bool replaceable(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  if (fs::is_empty(dir, ec) && !ec) return true;
  return fs::is_regular_file(dir / kSessionFileName, ec);
}

Status check_relative(const std::string& relative, const fs::path& where) {
  const fs::path p(relative);
  if (relative.empty() || p.is_absolute())
    return make_error(ErrorCode::InvalidArgument,
                      where.string() + ": '" + relative + "' must be a relative path");
  for (const fs::path& part : p)
    if (part == "..")
      return make_error(ErrorCode::InvalidArgument,
                        where.string() + ": '" + relative + "' must not contain '..'");
  return ok_status();
}

// A writer killed before finish() (SIGKILL, power loss) leaves its hidden
// folder "<parent>/.<name>.partial-<pid>-<serial>" behind; one killed inside
// the fallback two-step swap of finish() may leave the previous session as
// "...partial-<pid>-<serial>.old" with no target. The next begin() for the
// same target cleans up after writers whose process is gone: it puts such a
// previous session back when the target is missing, and removes the rest.
// Folders of live processes are left alone.
void recover_stale_partials(const fs::path& target) {
  std::string prefix = ".";  // piecewise, as in begin(): GCC 12 -Wrestrict
  prefix += target.filename().string();
  prefix += ".partial-";
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const size_t dash = rest.find('-');
    const std::string digits = rest.substr(0, dash);
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    stale.push_back(it->path());
  }
  std::sort(stale.begin(), stale.end());
  for (const fs::path& p : stale) {
    std::error_code e;
    const std::string name = p.filename().string();
    const bool previous = name.size() > 4 && name.compare(name.size() - 4, 4, ".old") == 0;
    if (previous && !fs::exists(target, e) && fs::is_regular_file(p / kSessionFileName, e)) {
      fs::rename(p, target, e);
      if (!e) continue;
    }
    fs::remove_all(p, e);
  }
}

}  // namespace

SessionWriter::SessionWriter(fs::path target, fs::path temp, const Options& options)
    : target_dir_(std::move(target)),
      temp_dir_(std::move(temp)),
      overwrite_(options.overwrite),
      image_compression_(options.image_compression) {}

SessionWriter::SessionWriter(SessionWriter&& other) noexcept
    : target_dir_(std::move(other.target_dir_)),
      temp_dir_(std::move(other.temp_dir_)),
      overwrite_(other.overwrite_),
      image_compression_(other.image_compression_),
      finished_(other.finished_),
      image_sizes_(std::move(other.image_sizes_)) {
  other.temp_dir_.clear();
  other.finished_ = true;
}

SessionWriter& SessionWriter::operator=(SessionWriter&& other) noexcept {
  if (this != &other) {
    discard();
    target_dir_ = std::move(other.target_dir_);
    temp_dir_ = std::move(other.temp_dir_);
    overwrite_ = other.overwrite_;
    image_compression_ = other.image_compression_;
    finished_ = other.finished_;
    image_sizes_ = std::move(other.image_sizes_);
    other.temp_dir_.clear();
    other.finished_ = true;
  }
  return *this;
}

SessionWriter::~SessionWriter() { discard(); }

void SessionWriter::discard() {
  if (!finished_ && !temp_dir_.empty()) {
    std::error_code ec;
    fs::remove_all(temp_dir_, ec);
  }
  temp_dir_.clear();
}

Result<SessionWriter> SessionWriter::begin(const fs::path& target_dir, const Options& options) {
  const fs::path target = normalised_target(target_dir);
  if (target.filename().empty() || target == target.root_path())
    return make_error(ErrorCode::InvalidArgument,
                      target_dir.string() + ": not a usable session folder path");
  recover_stale_partials(target);
  std::error_code ec;
  if (fs::exists(target, ec)) {
    if (!options.overwrite)
      return make_error(ErrorCode::InvalidArgument,
                        target.string() + ": already exists (pass --force to replace it)");
    if (!replaceable(target))
      return make_error(ErrorCode::InvalidArgument,
                        target.string() + ": exists and is neither empty nor a session folder; "
                                          "refusing to replace it");
  }
  const fs::path parent = target.parent_path();
  fs::create_directories(parent, ec);
  if (ec)
    return make_error(ErrorCode::Io, parent.string() + ": cannot create folder: " + ec.message());
  // Appending piece by piece (rather than "." + name + ...) also avoids a
  // GCC 12 -Wrestrict false positive.
  std::string hidden = ".";
  hidden += target.filename().string();
  hidden += ".partial-";
  hidden += std::to_string(::getpid());
  hidden += "-";
  hidden += std::to_string(g_writer_serial.fetch_add(1));
  const fs::path temp = parent / hidden;
  fs::remove_all(temp, ec);  // a leftover of an earlier process with the same pid
  if (!fs::create_directory(temp, ec) || ec)
    return make_error(ErrorCode::Io, temp.string() + ": cannot create temporary session folder: " +
                                         (ec ? ec.message() : std::string("already exists")));
  return SessionWriter(target, temp, options);
}

Result<fs::path> SessionWriter::path_for(const std::string& relative) {
  if (finished_ || temp_dir_.empty())
    return make_error(ErrorCode::InvalidArgument, target_dir_.string() + ": writer already finished");
  WTEX_TRY(check_relative(relative, target_dir_));
  const fs::path full = temp_dir_ / fs::path(relative);
  std::error_code ec;
  fs::create_directories(full.parent_path(), ec);
  if (ec)
    return make_error(ErrorCode::Io, full.parent_path().string() + ": cannot create folder: " + ec.message());
  return full;
}

Status SessionWriter::add_image(const ImageEntry& entry, const ImageF& image) {
  auto format = image_format_from_path(entry.file);
  if (!format) return format.error();
  if (*format != entry.format)
    return make_error(ErrorCode::InvalidArgument, target_dir_.string() + ": '" + entry.file +
                                                      "' does not match the entry's format " +
                                                      image_format_name(entry.format));
  auto path = path_for(entry.file);
  if (!path) return path.error();
  WTEX_TRY(write_image(image, *path, entry.bit_depth, entry.transfer, image_compression_));
  {
    const std::lock_guard<std::mutex> lock(image_sizes_mutex_);
    image_sizes_[entry.file] = {image.width, image.height};
  }
  return ok_status();
}

Status SessionWriter::write_image_file(const std::string& relative, const ImageF& image,
                                       int bit_depth, TransferFunction tf) {
  auto path = path_for(relative);
  if (!path) return path.error();
  WTEX_TRY(write_image(image, *path, bit_depth, tf));
  {
    const std::lock_guard<std::mutex> lock(image_sizes_mutex_);
    image_sizes_[relative] = {image.width, image.height};
  }
  return ok_status();
}

Status SessionWriter::write_mesh(const std::string& relative, const Mesh& mesh) {
  auto path = path_for(relative);
  if (!path) return path.error();
  return write_gltf(mesh, *path);
}

Status SessionWriter::finish(const Session& session) {
  if (finished_ || temp_dir_.empty())
    return make_error(ErrorCode::InvalidArgument, target_dir_.string() + ": writer already finished");
  const std::string what = (target_dir_ / kSessionFileName).string();
  WTEX_TRY(validate_session(session, temp_dir_, what));
  // Sizes of the images this writer wrote must match the camera; checking
  // here costs nothing, while load_session only checks when decoding.
  if (session.camera) {
    const Intrinsics& k = session.camera->intrinsics;
    for (size_t i = 0; i < session.images.size(); ++i) {
      auto it = image_sizes_.find(session.images[i].file);
      if (it != image_sizes_.end() && (it->second.first != k.width || it->second.second != k.height))
        return make_error(ErrorCode::InvalidData,
                          what + ": images[" + std::to_string(i) + "] ('" + session.images[i].file +
                              "'): size " + std::to_string(it->second.first) + "x" +
                              std::to_string(it->second.second) + " differs from the camera's " +
                              std::to_string(k.width) + "x" + std::to_string(k.height));
    }
  }
  WTEX_TRY(write_file_atomic(temp_dir_ / kSessionFileName, session_to_json(session).dump(2) + "\n"));

  std::error_code ec;
  fs::path old;
  if (fs::exists(target_dir_, ec)) {
    if (!overwrite_ || !replaceable(target_dir_))
      return make_error(ErrorCode::InvalidArgument,
                        target_dir_.string() + ": appeared while writing and may not be replaced");
    // One atomic swap where the file system supports it: the target path
    // never stops holding a complete session, even under SIGKILL.
    if (::renameat2(AT_FDCWD, temp_dir_.c_str(), AT_FDCWD, target_dir_.c_str(), RENAME_EXCHANGE) == 0) {
      finished_ = true;
      const fs::path previous = temp_dir_;  // now holds the old session
      temp_dir_.clear();
      fs::remove_all(previous, ec);
      return ok_status();
    }
    old = temp_dir_;
    old += ".old";
    fs::rename(target_dir_, old, ec);
    if (ec)
      return make_error(ErrorCode::Io, target_dir_.string() + ": cannot move the old session aside: " +
                                           ec.message());
  }
  fs::rename(temp_dir_, target_dir_, ec);
  if (ec) {
    std::error_code restore;
    if (!old.empty()) fs::rename(old, target_dir_, restore);
    return make_error(ErrorCode::Io, target_dir_.string() + ": cannot rename the finished session into "
                                                            "place: " + ec.message());
  }
  finished_ = true;
  temp_dir_.clear();
  if (!old.empty()) fs::remove_all(old, ec);
  return ok_status();
}

Status write_session(const Session& session, const fs::path& dir, const Mesh* mesh,
                     const std::vector<ImageF>& images, const SessionWriter::Options& options) {
  if (images.size() != session.images.size())
    return make_error(ErrorCode::InvalidArgument,
                      dir.string() + ": " + std::to_string(images.size()) + " images given for " +
                          std::to_string(session.images.size()) + " image entries");
  auto writer = SessionWriter::begin(dir, options);
  if (!writer) return writer.error();
  if (mesh) {
    if (session.mesh_file.empty())
      return make_error(ErrorCode::InvalidArgument, dir.string() + ": a mesh was given but session.mesh is empty");
    WTEX_TRY(writer->write_mesh(session.mesh_file, *mesh));
  }
  for (size_t i = 0; i < images.size(); ++i) WTEX_TRY(writer->add_image(session.images[i], images[i]));
  return writer->finish(session);
}

}  // namespace wtex
