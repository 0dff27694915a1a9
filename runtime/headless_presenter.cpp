#include "runtime/headless_presenter.h"

#include <unistd.h>

#include <cstdio>
#include <system_error>

#include "common/core/atomic_file.h"
#include "common/image/image_io.h"
#include "runtime/viewer.h"

namespace wtex::runtime {

Result<HeadlessPresenter> HeadlessPresenter::make(const std::filesystem::path& out, uint32_t frame_count) {
  auto f = image_format_from_path(out);
  if (!f) return f.error();
  // Checked before any rendering, and so that an error names the output, not
  // the hidden staging file beside it.
  const std::filesystem::path folder = out.parent_path();
  std::error_code ec;
  if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
    return make_error(ErrorCode::NotFound, out.string() + ": the output folder " + folder.string() + " does not exist");
  HeadlessPresenter p;
  p.out_ = out;
  p.frames_ = frame_count;
  p.exr_ = f.value() == ImageFileFormat::Exr;
  return p;
}

HeadlessPresenter::HeadlessPresenter(HeadlessPresenter&& o) noexcept
    : out_(std::move(o.out_)), frames_(o.frames_), exr_(o.exr_), staged_(std::move(o.staged_)) {
  o.staged_.clear();  // the moved-from presenter must not remove our staged frames
}

HeadlessPresenter::~HeadlessPresenter() {
  for (uint32_t i : staged_) {
    std::error_code ec;
    std::filesystem::remove(staging_path_of(i), ec);
  }
}

std::filesystem::path HeadlessPresenter::path_of(uint32_t index) const {
  if (frames_ <= 1) return out_;
  char suffix[16];
  std::snprintf(suffix, sizeof(suffix), "_%04u", index);
  std::filesystem::path p = out_;
  p.replace_filename(out_.stem().string() + suffix + out_.extension().string());
  return p;
}

namespace {
// ".<stem>.pending-": what comes before the pid in a staged frame's name.
std::string staging_prefix(const std::filesystem::path& target) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on
  // a "." + std::string chain.
  std::string prefix = ".";
  prefix += target.stem().string();
  prefix += ".pending-";
  return prefix;
}
}  // namespace

std::filesystem::path HeadlessPresenter::staging_path_of(uint32_t index) const {
  const std::filesystem::path target = path_of(index);
  std::filesystem::path p = target;
  // Keeps the extension: write_image picks the format by it.
  std::string name = staging_prefix(target);
  name += std::to_string(::getpid());
  name += target.extension().string();
  p.replace_filename(name);
  return p;
}

Result<bool> HeadlessPresenter::present(const Frame& frame) {
  if (frame.image) {
    WTEX_TRY(stage(*frame.image, frame.index));
    return true;
  }
  if (!frame.viewer) return make_error(ErrorCode::InvalidArgument, "a frame with neither a render nor an image");
  auto img = frame.viewer->read_frame();
  if (!img)
    return make_error(img.error().code(), "reading back frame " + std::to_string(frame.index + 1) + " of " +
                                              std::to_string(frames_) + ": " + img.error().detail());
  WTEX_TRY(stage(img.value(), frame.index));
  return true;
}

Status HeadlessPresenter::stage(const ImageF& frame, uint32_t index) {
  const std::filesystem::path p = staging_path_of(index);
  // A killed run (SIGKILL: no destructor) leaves its staged frame; remove
  // those of processes that are gone before staging this one.
  const std::filesystem::path target = path_of(index);
  remove_files_of_dead_processes(target.parent_path(), staging_prefix(target), target.extension().string());
  Status st = exr_ ? write_image(frame, p, 32, TransferFunction::Linear) : write_image(frame, p, 8, TransferFunction::Srgb);
  if (!st) return make_error(st.error().code(), path_of(index).string() + ": " + st.error().detail());
  staged_.push_back(index);
  return ok_status();
}

Status HeadlessPresenter::commit() {
  while (!staged_.empty()) {
    const uint32_t i = staged_.front();
    std::error_code ec;
    std::filesystem::rename(staging_path_of(i), path_of(i), ec);
    if (ec) return make_error(ErrorCode::Io, path_of(i).string() + ": cannot move the finished frame into place: " + ec.message());
    staged_.erase(staged_.begin());
  }
  return ok_status();
}

}  // namespace wtex::runtime
