// Where finished frames go. The renderer hands each frame to a Presenter and
// never knows whether it lands in a file (headless) or, later, a window.
#pragma once

#include <cstdint>

#include "common/core/result.h"
#include "common/image/image.h"

namespace wtex::runtime {

class Presenter {
 public:
  virtual ~Presenter() = default;
  // `frame` is linear RGB; `index` counts frames from 0.
  virtual Status present(const ImageF& frame, uint32_t index) = 0;
};

}  // namespace wtex::runtime
