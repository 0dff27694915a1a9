// Headless presenter: writes each frame to a file, atomically (temp +
// rename), PNG as 8-bit sRGB or EXR as linear float32 by the extension.
// With several frames, frame i of "out.png" goes to "out_0000.png", ...
#pragma once

#include <filesystem>

#include "runtime/presenter.h"

namespace wtex::runtime {

class HeadlessPresenter : public Presenter {
 public:
  // InvalidArgument for an extension other than .png / .exr.
  static Result<HeadlessPresenter> make(const std::filesystem::path& out, uint32_t frame_count);
  Status present(const ImageF& frame, uint32_t index) override;
  std::filesystem::path path_of(uint32_t index) const;

 private:
  std::filesystem::path out_;
  uint32_t frames_ = 1;
  bool exr_ = false;
};

}  // namespace wtex::runtime
