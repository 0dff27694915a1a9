// Headless presenter: writes each frame to a file, PNG as 8-bit sRGB or EXR
// as linear float32 by the extension, reading the viewer's frame back from
// the GPU. With several frames, frame i of "out.png" goes to
// "out_0000.png", ...
// Frames are staged: each is written (atomically) to a hidden
// ".<name>.pending-<pid><ext>" beside its target and only commit() renames
// them all into place, so a run that fails at frame k (a GPU fault, a full
// disk) leaves none of its frames at the output paths; the destructor removes
// whatever was staged but not committed.
#pragma once

#include <filesystem>
#include <vector>

#include "runtime/presenter.h"

namespace wtex::runtime {

class HeadlessPresenter : public Presenter {
 public:
  // InvalidArgument for an extension other than .png / .exr.
  // NotFound when the output folder does not exist.
  static Result<HeadlessPresenter> make(const std::filesystem::path& out, uint32_t frame_count);
  HeadlessPresenter() = default;
  HeadlessPresenter(HeadlessPresenter&& o) noexcept;
  HeadlessPresenter& operator=(HeadlessPresenter&&) = delete;
  HeadlessPresenter(const HeadlessPresenter&) = delete;
  HeadlessPresenter& operator=(const HeadlessPresenter&) = delete;
  ~HeadlessPresenter() override;

  Result<bool> begin_frame() override { return true; }
  // Stages the frame; a read-back error names the frame ("reading back
  // frame 2 of 3: ...").
  Result<bool> present(const Frame& frame) override;
  // Stages a CPU frame (linear RGB) as frame `index`.
  Status stage(const ImageF& frame, uint32_t index);
  // Moves every staged frame to its output path.
  Status commit();
  std::filesystem::path path_of(uint32_t index) const;

 private:
  std::filesystem::path staging_path_of(uint32_t index) const;
  std::filesystem::path out_;
  uint32_t frames_ = 1;
  bool exr_ = false;
  std::vector<uint32_t> staged_;  // frame indices written to their staging paths, not yet committed
};

}  // namespace wtex::runtime
