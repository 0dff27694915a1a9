// CPU decoders of the two baseline containers (docs/encoder.md, "Methods"):
// eigen-texture (per-triangle PCA) and jpeg2000 (OpenJPEG per view). Both
// give back what wtex-eval scores, in the layout of the wavelet residual
// blocks: per face and channel a [x][y][grid] tensor over the m×m patch
// (x slowest, grid fastest), unused lower-right half mirrored from the used
// one. There is no reflection model in these containers: the blocks are the
// reconstructed input itself.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "common/container/container_reader.h"
#include "common/core/result.h"

namespace wtex::baselines {

class BaselineDecoder {
 public:
  virtual ~BaselineDecoder() = default;
  // Three blocks of m·m·views floats. Safe to call from several threads.
  virtual Status decode_face(size_t face, std::array<std::vector<float>, 3>& blocks) const = 0;
  virtual const char* method() const = 0;
};

// nullptr when the container holds neither baseline section; an error
// (naming `name`) when a section does not decode. A jpeg2000 container is
// decoded whole here (every view's codestream, `threads` at a time).
Result<std::unique_ptr<BaselineDecoder>> make_baseline_decoder(const container::ContainerView& view,
                                                               const std::string& name, int threads = 0);

}  // namespace wtex::baselines
