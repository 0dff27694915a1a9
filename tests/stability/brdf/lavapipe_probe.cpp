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
  auto inb = upload_buffer(c, as_bytes(in), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "probe inputs");
  if (!inb.ok()) return inb.error();
  auto outb = create_buffer(c, out_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "probe outputs");
  if (!outb.ok()) return outb.error();
  const BindingSpec bindings[] = {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                  {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
  auto pipeline = create_compute_pipeline(c, bindings, brdf_stability_probe_comp, {}, 4, "brdf stability probe");
  if (!pipeline.ok()) return pipeline.error();
  auto set = allocate_set(c, pipeline->set_layout, bindings, "brdf stability probe");
  if (!set.ok()) return set.error();
  write_buffer(c, set->set, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, inb->buffer);
  write_buffer(c, set->set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, outb->buffer);
  const uint32_t count = static_cast<uint32_t>(cases.size());
  const VkPipelineLayout pl = pipeline->layout;
  Status st = c.submit_and_wait([&](VkCommandBuffer cb) {
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline->pipeline);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pl, 0, 1, &set->set, 0, nullptr);
    vkCmdPushConstants(cb, pl, VK_SHADER_STAGE_COMPUTE_BIT, 0, 4, &count);
    vkCmdDispatch(cb, (count + 63) / 64, 1, 1);  // local_size_x = 64 in the shader
  });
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
