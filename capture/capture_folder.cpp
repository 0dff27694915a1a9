// The in-progress capture folder (see capture_folder.h).
#include "capture/capture_folder.h"

#include "common/core/atomic_file.h"

namespace wtex::capture {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSettingsFile = "capture.json";
constexpr const char* kProgressFile = "progress.json";

Result<nlohmann::json> read_json(const fs::path& p) {
  auto text = read_file(p, 64u << 20);
  if (!text) return text.error();
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded()) return make_error(ErrorCode::InvalidData, p.string() + ": not valid JSON");
  return j;
}

// The first key whose values differ, as "key: old -> new".
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b) {
  for (auto it = a.begin(); it != a.end(); ++it)
    if (!b.contains(it.key()) || b[it.key()] != it.value())
      return it.key() + ": " + it.value().dump() + " -> " + (b.contains(it.key()) ? b[it.key()].dump() : "absent");
  for (auto it = b.begin(); it != b.end(); ++it)
    if (!a.contains(it.key())) return it.key() + ": absent -> " + it.value().dump();
  return "";
}

}  // namespace

fs::path CaptureFolder::path_for(const fs::path& target) {
  fs::path t = fs::absolute(target).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();
  std::string hidden = ".";
  hidden += t.filename().string();
  hidden += ".capture";
  return t.parent_path() / hidden;
}

Result<CaptureFolder> CaptureFolder::open(const fs::path& target, const nlohmann::json& settings, FolderMode mode) {
  CaptureFolder f;
  f.dir_ = path_for(target);
  std::error_code ec;
  const bool exists = fs::exists(f.dir_ / kSettingsFile, ec);
  if (mode == FolderMode::Restart && fs::exists(f.dir_, ec)) {
    fs::remove_all(f.dir_, ec);
    if (ec) return make_error(ErrorCode::Io, f.dir_.string() + ": cannot remove the interrupted capture: " + ec.message());
  } else if (mode == FolderMode::Fresh && exists) {
    return make_error(ErrorCode::InvalidArgument,
                      f.dir_.string() + ": an interrupted capture of " + target.string() +
                          " is here; pass --resume to continue it or --restart to discard it");
  } else if (mode == FolderMode::Resume) {
    if (!exists)
      return make_error(ErrorCode::InvalidArgument, f.dir_.string() + ": no interrupted capture of " + target.string() +
                                                        " to resume (run without --resume to start one)");
    auto old = read_json(f.dir_ / kSettingsFile);
    if (!old) return old.error();
    if (*old != settings)
      return make_error(ErrorCode::InvalidArgument,
                        f.dir_.string() + ": --resume needs the settings of the interrupted capture; " +
                            first_difference(*old, settings) + " (use --restart to start over with new settings)");
    auto progress = read_json(f.dir_ / kProgressFile);
    if (!progress) return progress.error();
    f.progress_ = *progress;
    f.resumed_ = true;
    return f;
  }
  fs::create_directories(f.dir_, ec);
  if (ec)
    return make_error(ErrorCode::Io, f.dir_.string() + ": cannot create the capture folder (is the output location "
                                                       "writable?): " + ec.message());
  WTEX_TRY(write_file_atomic(f.dir_ / kSettingsFile, settings.dump(2) + "\n"));
  f.progress_ = {{"shots", nlohmann::json::object()}};
  WTEX_TRY(f.save_progress());
  return f;
}

bool CaptureFolder::shot_done(const std::string& file) const {
  std::error_code ec;
  return progress_["shots"].contains(file) && fs::is_regular_file(dir_ / file, ec);
}

size_t CaptureFolder::shots_done() const {
  size_t n = 0;
  for (auto it = progress_["shots"].begin(); it != progress_["shots"].end(); ++it) n += shot_done(it.key()) ? 1 : 0;
  return n;
}

Status CaptureFolder::record_shot(const std::string& file, const nlohmann::json& stats) {
  progress_["shots"][file] = stats;
  return save_progress();
}

Status CaptureFolder::set(const std::string& key, const nlohmann::json& value) {
  progress_[key] = value;
  return save_progress();
}

Status CaptureFolder::save_progress() { return write_file_atomic(dir_ / kProgressFile, progress_.dump(2) + "\n"); }

void CaptureFolder::remove() {
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

}  // namespace wtex::capture
