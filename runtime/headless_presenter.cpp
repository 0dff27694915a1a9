#include "runtime/headless_presenter.h"

#include <cstdio>

#include "common/image/image_io.h"

namespace wtex::runtime {

Result<HeadlessPresenter> HeadlessPresenter::make(const std::filesystem::path& out, uint32_t frame_count) {
  auto f = image_format_from_path(out);
  if (!f) return f.error();
  HeadlessPresenter p;
  p.out_ = out;
  p.frames_ = frame_count;
  p.exr_ = f.value() == ImageFileFormat::Exr;
  return p;
}

std::filesystem::path HeadlessPresenter::path_of(uint32_t index) const {
  if (frames_ <= 1) return out_;
  char suffix[16];
  std::snprintf(suffix, sizeof(suffix), "_%04u", index);
  std::filesystem::path p = out_;
  p.replace_filename(out_.stem().string() + suffix + out_.extension().string());
  return p;
}

Status HeadlessPresenter::present(const ImageF& frame, uint32_t index) {
  const std::filesystem::path p = path_of(index);
  if (exr_) return write_image(frame, p, 32, TransferFunction::Linear);
  return write_image(frame, p, 8, TransferFunction::Srgb);
}

}  // namespace wtex::runtime
