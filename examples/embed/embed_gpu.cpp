// embed_gpu OBJECT.wtex VIEW OUT.ppm: renders captured view VIEW on the GPU
// (lavapipe without one) through the installed package, writes OUT.ppm, and
// checks the frame against the CPU render of the same view.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <wavetex/vulkan.h>

#include "ppm.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: embed_gpu OBJECT.wtex VIEW OUT.ppm\n");
    return 2;
  }
  try {
    const uint32_t view = static_cast<uint32_t>(std::strtoul(argv[2], nullptr, 10));
    wavetex::GpuRenderer gpu = wavetex::GpuRenderer::open(argv[1]);
    const wavetex::GpuFrame frame = gpu.render_view(view);
    const wavetex::Image cpu = wavetex::Object::open(argv[1]).render_view(view, frame.image.width, frame.image.height);
    // Mean |GPU - CPU| over the pixels both cover.
    double diff = 0;
    size_t both = 0;
    for (size_t i = 0; i < size_t(cpu.width) * cpu.height; ++i) {
      if (cpu.pixels[i * 4 + 3] < 0.5f || frame.image.pixels[i * 4 + 3] < 0.5f) continue;
      for (int c = 0; c < 3; ++c) diff += std::fabs(cpu.pixels[i * 4 + c] - frame.image.pixels[i * 4 + c]);
      ++both;
    }
    const double mean = both ? diff / (3.0 * both) : 1.0;  // no shared pixel: a failure
    std::printf("%s: view %u %ux%u, decode %.2f ms, draw %.2f ms, %zu pixels, mean |GPU - CPU| %.5f\n",
                gpu.device_name().c_str(), view, frame.image.width, frame.image.height, frame.decode_ms, frame.draw_ms,
                both, mean);
    if (!write_ppm(frame.image, argv[3])) {
      std::fprintf(stderr, "embed_gpu: cannot write %s\n", argv[3]);
      return 1;
    }
    return both > 0 && mean < 0.01 ? 0 : 1;
  } catch (const wavetex::Error& e) {
    std::fprintf(stderr, "embed_gpu: %s\n", e.what());
    return 1;
  }
}
