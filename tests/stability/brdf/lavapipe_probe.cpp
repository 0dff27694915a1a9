#include "tests/stability/brdf/lavapipe_probe.h"

#include <cstdlib>
#include <cstring>

#include "runtime/pipeline_util.h"
#include "runtime/vk_context.h"
#include "runtime/vk_resources.h"
#include "wtex_shaders/brdf_stability_probe_comp.h"

namespace wtex::stability {

using namespace wtex::runtime;

namespace {
constexpr uint32_t kInFloats = 16, kOutFloats = 8;  // per case, as the probe shader reads/writes
}  // namespace

Result<ProbeRun> run_probe_on_lavapipe(const std::vector<BrdfCase>& cases) {
  setenv("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
  ContextOptions opts;
  opts.validation = true;
  auto ctx = Context::create(opts);
  if (!ctx.ok()) return ctx.error();
  const Context& c = *ctx.value();

  std::vector<float> in;
  in.reserve(cases.size() * kInFloats);
  for (const BrdfCase& k : cases) {
    for (const glm::vec3& v : {k.n, k.l, k.v}) in.insert(in.end(), {v.x, v.y, v.z});
    in.insert(in.end(), {k.k, k.sigma, k.eta, k.p.x, k.p.y, k.p.z, float(k.mode)});
  }
  const uint64_t out_bytes = cases.size() * kOutFloats * sizeof(float);
  auto inb = upload_buffer(c, as_bytes(in), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  if (!inb.ok()) return inb.error();
  auto outb = create_buffer(c, out_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!outb.ok()) return outb.error();
  const BindingSpec bindings[] = {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                  {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
  auto sl = create_set_layout(c, bindings);
  if (!sl.ok()) return sl.error();
  auto set = allocate_set(c, sl.value(), bindings);
  if (!set.ok()) return set.error();
  write_buffer(c, set->set, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, inb->buffer);
  write_buffer(c, set->set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, outb->buffer);

  VkPushConstantRange pr{VK_SHADER_STAGE_COMPUTE_BIT, 0, 4};
  VkDescriptorSetLayout setl = sl.value();
  VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  li.setLayoutCount = 1;
  li.pSetLayouts = &setl;
  li.pushConstantRangeCount = 1;
  li.pPushConstantRanges = &pr;
  VkPipelineLayout pl = VK_NULL_HANDLE;
  if (vkCreatePipelineLayout(c.device(), &li, nullptr, &pl) != VK_SUCCESS)
    return make_error(ErrorCode::Unsupported, "vkCreatePipelineLayout failed");
  auto sm = create_shader(c, brdf_stability_probe_comp);
  if (!sm.ok()) {
    vkDestroyPipelineLayout(c.device(), pl, nullptr);
    return sm.error();
  }
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = sm.value();
  ci.stage.pName = "main";
  ci.layout = pl;
  VkPipeline p = VK_NULL_HANDLE;
  if (vkCreateComputePipelines(c.device(), VK_NULL_HANDLE, 1, &ci, nullptr, &p) != VK_SUCCESS) {
    vkDestroyPipelineLayout(c.device(), pl, nullptr);
    return make_error(ErrorCode::Unsupported, "vkCreateComputePipelines failed");
  }
  const uint32_t count = static_cast<uint32_t>(cases.size());
  Status st = c.submit_and_wait([&](VkCommandBuffer cb) {
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pl, 0, 1, &set->set, 0, nullptr);
    vkCmdPushConstants(cb, pl, VK_SHADER_STAGE_COMPUTE_BIT, 0, 4, &count);
    vkCmdDispatch(cb, (count + 63) / 64, 1, 1);  // local_size_x = 64 in the shader
  });
  vkDestroyPipeline(c.device(), p, nullptr);
  vkDestroyPipelineLayout(c.device(), pl, nullptr);
  if (!st.ok()) return st.error();
  auto bytes = read_buffer(c, outb.value(), out_bytes);
  if (!bytes.ok()) return bytes.error();
  std::vector<float> raw(cases.size() * kOutFloats);
  std::memcpy(raw.data(), bytes->data(), out_bytes);

  ProbeRun run;
  run.device = c.device_name();
  run.outputs.resize(cases.size());
  for (size_t i = 0; i < cases.size(); ++i) {
    const float* r = &raw[i * kOutFloats];
    run.outputs[i] = {r[0], r[1], r[2], r[3], glm::vec3(r[4], r[5], r[6]), r[7]};
  }
  run.validation_faults = c.validation_faults();
  return run;
}

}  // namespace wtex::stability
