// The renderer on the example's own Vulkan device (GpuRenderer::open_on),
// recording into the example's own command buffer and image
// (record_view_into), as an engine that draws wavetex objects among its own
// work would.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

struct AppRender {
  std::vector<float> pixels;    // the first frame of the view, RGBA floats, row-major
  bool same_again = false;      // the view again after another view gave the same pixels
  uint32_t validation_faults = 0;  // warnings and errors the example's own messenger counted
};

// Captured view `view` at width x height on a device of the example's own
// (the physical device named `device_name`), three frames: `view`, `other`
// (a different view, so that the third decodes again), `view`.
AppRender render_on_app_device(const std::string& path, uint32_t view, uint32_t other, uint32_t width,
                               uint32_t height, const std::string& device_name, bool validation);
