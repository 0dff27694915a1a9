// The folder a capture works in until it is complete:
//   <parent>/.<name>.capture/
//     capture.json    the settings (written first; --resume must match them)
//     progress.json   the shots finished so far, the dark frame, the applied controls
//     dark.exr, view_*_pol*.exr   linear images, each written atomically
// A Ctrl-C or a kill leaves this folder and nothing at the target path;
// --resume continues from it. Only when every shot is done is the session
// assembled (SessionWriter) and this folder removed.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "common/core/result.h"

namespace wtex::capture {

enum class FolderMode {
  Fresh,    // the folder must not exist yet
  Resume,   // the folder must exist, with the same settings
  Restart,  // discard an existing folder, then start fresh
};

class CaptureFolder {
 public:
  static std::filesystem::path path_for(const std::filesystem::path& target);

  // Creates or reopens the folder. Errors name the folder: Io when it cannot
  // be created or written (an unwritable output location is found here,
  // before the camera is touched), InvalidArgument for Fresh over an
  // interrupted capture (the message says to pass --resume or --restart),
  // for Resume with nothing to resume, or with different settings (naming
  // the first setting that differs).
  static Result<CaptureFolder> open(const std::filesystem::path& target, const nlohmann::json& settings,
                                    FolderMode mode);

  const std::filesystem::path& dir() const { return dir_; }
  bool resumed() const { return resumed_; }
  // A shot counts as done when progress.json lists it and its file exists.
  bool shot_done(const std::string& file) const;
  size_t shots_done() const;
  const nlohmann::json& progress() const { return progress_; }
  // Records a finished shot (after its image was written) atomically.
  Status record_shot(const std::string& file, const nlohmann::json& stats);
  // Stores any other progress value ("dark", "controls", "resumes") atomically.
  Status set(const std::string& key, const nlohmann::json& value);
  // Deletes the folder (after the session was assembled).
  void remove();

 private:
  Status save_progress();
  std::filesystem::path dir_;
  nlohmann::json progress_;
  bool resumed_ = false;
};

}  // namespace wtex::capture
