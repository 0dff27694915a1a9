#include "app_render.h"

#include <stdexcept>

#include <wavetex/vulkan.h>

#include "app_device.h"
#include "target_image.h"

namespace {

void check(VkResult r, const char* what) {
  if (r != VK_SUCCESS) throw std::runtime_error(std::string(what) + " failed: VkResult " + std::to_string(r));
}

// One frame as the application's frame loop would make it: its command
// buffer begun, the renderer's commands recorded into it (the application
// could record its own before and after), submitted with a fence, waited
// for before the next frame is recorded; then the image read back.
std::vector<float> frame(const AppDevice& app, wavetex::GpuRenderer& gpu, VkCommandBuffer cb, VkFence fence,
                         uint32_t view, const OwnImage& own) {
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(cb, &bi), "vkBeginCommandBuffer");
  const wavetex::TargetImage target{own.image, VK_FORMAT_R32G32B32A32_SFLOAT, own.width, own.height,
                                    VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
  gpu.record_view_into(cb, view, target);
  check(vkEndCommandBuffer(cb), "vkEndCommandBuffer");
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cb;
  check(vkQueueSubmit(app.vk.queue, 1, &si, fence), "vkQueueSubmit");
  check(vkWaitForFences(app.vk.device, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  check(vkResetFences(app.vk.device, 1, &fence), "vkResetFences");
  return read_rgba32f_image(app.vk, own);
}

}  // namespace

AppRender render_on_app_device(const std::string& path, uint32_t view, uint32_t other, uint32_t width,
                               uint32_t height, const std::string& device_name, bool validation) {
  AppDevice app = create_app_device(device_name, validation);
  AppRender result;
  {
    // The renderer goes before the device it was given.
    wavetex::GpuRenderer gpu = wavetex::GpuRenderer::open_on(path, app.vk);
    OwnImage own = create_rgba32f_image(app.vk, width, height);
    VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pi.queueFamilyIndex = app.vk.queue_family;
    VkCommandPool pool;
    check(vkCreateCommandPool(app.vk.device, &pi, nullptr, &pool), "vkCreateCommandPool");
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = pool;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VkCommandBuffer cb;
    check(vkAllocateCommandBuffers(app.vk.device, &ai, &cb), "vkAllocateCommandBuffers");
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence;
    check(vkCreateFence(app.vk.device, &fi, nullptr, &fence), "vkCreateFence");
    result.pixels = frame(app, gpu, cb, fence, view, own);
    frame(app, gpu, cb, fence, other, own);
    result.same_again = frame(app, gpu, cb, fence, view, own) == result.pixels;
    vkDestroyFence(app.vk.device, fence, nullptr);
    vkDestroyCommandPool(app.vk.device, pool, nullptr);
    destroy_image(app.vk, own);
  }
  destroy_app_device(app);  // the layer reports leaks here: counted too
  result.validation_faults = app.faults->load();
  return result;
}
