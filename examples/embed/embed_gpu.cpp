// embed_gpu OBJECT.wtex VIEW OUT.ppm [--validation]: renders captured view
// VIEW on the GPU (lavapipe without one) through the installed package, three
// ways: read back to host memory (written to OUT.ppm and checked against the
// CPU render of the same view); into an image of the example's own on the
// renderer's device (render_view_into); and on a Vulkan device of the
// example's own, recorded into its own command buffer and image
// (open_on + record_view_into, app_render.h). The last two must hold the same
// pixels as the first, validation must stay silent on both devices, and a
// render after each must give the first frame again.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <wavetex/vulkan.h>

#include "app_render.h"
#include "ppm.h"
#include "target_image.h"

namespace {

// Mean |a - b| over the RGB of the pixels both cover (alpha > 1/2); -1 when none.
double mean_difference(const wavetex::Image& a, const std::vector<float>& b, size_t* both) {
  double diff = 0;
  *both = 0;
  for (size_t i = 0; i < size_t(a.width) * a.height; ++i) {
    if (a.pixels[i * 4 + 3] < 0.5f || b[i * 4 + 3] < 0.5f) continue;
    for (int c = 0; c < 3; ++c) diff += std::fabs(a.pixels[i * 4 + c] - b[i * 4 + c]);
    ++*both;
  }
  return *both ? diff / (3.0 * double(*both)) : -1.0;  // *both > 0 in the division
}

// The frame in the example's own image, read back.
std::vector<float> render_into_own_image(wavetex::GpuRenderer& gpu, uint32_t view, uint32_t w, uint32_t h) {
  const wavetex::VulkanDevice& vk = gpu.vulkan();
  OwnImage own = create_rgba32f_image(vk, w, h);
  wavetex::TargetImage target{own.image, VK_FORMAT_R32G32B32A32_SFLOAT, w, h, VK_IMAGE_LAYOUT_UNDEFINED,
                              VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
  gpu.render_view_into(view, target);
  std::vector<float> pixels = read_rgba32f_image(vk, own);
  destroy_image(vk, own);
  return pixels;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && !(argc == 5 && std::strcmp(argv[4], "--validation") == 0)) {
    std::fprintf(stderr, "usage: embed_gpu OBJECT.wtex VIEW OUT.ppm [--validation]\n");
    return 2;
  }
  try {
    const uint32_t view = static_cast<uint32_t>(std::strtoul(argv[2], nullptr, 10));
    wavetex::GpuOptions options;
    options.validation = argc == 5;
    wavetex::GpuRenderer gpu = wavetex::GpuRenderer::open(argv[1], options);
    const wavetex::GpuFrame frame = gpu.render_view(view);
    const uint32_t w = frame.image.width, h = frame.image.height;
    const wavetex::Object object = wavetex::Object::open(argv[1]);
    const wavetex::Image cpu = object.render_view(view, w, h);
    size_t both = 0, both_own = 0, both_app = 0;
    const double cpu_diff = mean_difference(frame.image, cpu.pixels, &both);
    const double own_diff = mean_difference(frame.image, render_into_own_image(gpu, view, w, h), &both_own);
    // The renderer goes on after a render_view_into: the same frame again.
    const bool same_again = gpu.render_view(view).image.pixels == frame.image.pixels;
    const uint32_t other = (view + 1) % object.info().view_count;  // view_count >= 1: VIEW was rendered
    const AppRender app = render_on_app_device(argv[1], view, other, w, h, gpu.device_name(), options.validation);
    const double app_diff = mean_difference(frame.image, app.pixels, &both_app);
    std::printf("%s: view %u %ux%u, decode %.2f ms, draw %.2f ms, %zu pixels, mean |GPU - CPU| %.5f, "
                "own image: %zu pixels, mean |own - read-back| %.6f, %u validation messages; "
                "own device: %zu pixels, mean |recorded - read-back| %.6f, %u validation messages\n",
                gpu.device_name().c_str(), view, w, h, frame.decode_ms, frame.draw_ms, both, cpu_diff, both_own,
                own_diff, gpu.validation_messages(), both_app, app_diff, app.validation_faults);
    if (!same_again) std::fprintf(stderr, "embed_gpu: a render after render_view_into differs\n");
    if (!app.same_again) std::fprintf(stderr, "embed_gpu: a recorded frame after another view differs\n");
    if (!write_ppm(frame.image, argv[3])) {
      std::fprintf(stderr, "embed_gpu: cannot write %s\n", argv[3]);
      return 1;
    }
    const bool ok = both > 0 && cpu_diff >= 0 && cpu_diff < 0.01 && both_own == both && own_diff == 0.0 && same_again &&
                    gpu.validation_messages() == 0 && both_app == both && app_diff == 0.0 && app.same_again &&
                    app.validation_faults == 0;
    return ok ? 0 : 1;
  } catch (const std::exception& e) {  // wavetex::Error, and the example's own Vulkan errors
    std::fprintf(stderr, "embed_gpu: %s\n", e.what());
    return 1;
  }
}
