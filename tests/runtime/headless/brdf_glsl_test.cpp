// The GLSL BRDF terms (shaders/brdf.glsl) against common/brdf on lavapipe,
// on a grid of angles with the edge cases the guards exist for.
#include <cmath>
#include <cstring>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "common/brdf/angles.h"
#include "common/brdf/lambert.h"
#include "common/brdf/torrance_sparrow.h"
#include "runtime/pipeline_util.h"
#include "runtime/vk_resources.h"
#include "runtime_test_util.h"
#include "wtex_shaders/brdf_probe_comp.h"

namespace {
using namespace wtex::runtime;

struct Case {
  glm::vec3 n, l, v;
  float k, sigma, eta;
};

glm::vec3 dir(float theta, float phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

std::vector<Case> cases() {
  std::vector<Case> out;
  const glm::vec3 n(0, 0, 1);
  const float pi = std::numbers::pi_v<float>;
  const float thetas[] = {0.0f, 0.3f, 1.0f, pi / 2 - 1e-4f, pi / 2, pi / 2 + 0.2f, pi - 1e-3f};  // grazing, back
  const float sigmas[] = {1e-6f, 0.05f, 0.3f, 10.0f};
  const float ks[] = {0.0f, 0.7f};
  for (float tl : thetas)
    for (float tv : thetas)
      for (float dphi : {0.0f, 1.0f, pi})
        for (float s : sigmas)
          for (float k : ks) out.push_back({n, dir(tl, 0), dir(tv, dphi), k, s, 1.5f});
  // L = −V exactly, N·H → 1 (mirror direction), unnormalised-by-rounding inputs.
  out.push_back({n, dir(0.4f, 0), -dir(0.4f, 0), 0.7f, 0.1f, 1.5f});
  out.push_back({n, dir(0.4f, 0), dir(0.4f, pi), 0.7f, 1e-6f, 1.5f});
  out.push_back({n, dir(1e-4f, 0), dir(1e-4f, pi), 0.7f, 1e-6f, 1.01f});
  out.push_back({glm::normalize(glm::vec3(0.3f, -0.2f, 0.9f)), dir(0.7f, 2.0f), dir(0.2f, -1.0f), 0.5f, 0.2f, 4.0f});
  return out;
}

TEST(BrdfGlsl, MatchesCommonBrdfOnLavapipe) {
  auto ctx = Context::create(runtime_test::test_context_options());
  ASSERT_TRUE(ctx.ok()) << ctx.error().message();
  const Context& c = *ctx.value();
  const std::vector<Case> cs = cases();
  std::vector<float> in;
  for (const Case& k : cs) {
    for (const glm::vec3& v : {k.n, k.l, k.v}) in.insert(in.end(), {v.x, v.y, v.z});
    in.insert(in.end(), {k.k, k.sigma, k.eta});
  }
  auto inb = upload_buffer(c, as_bytes(in), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "probe inputs");
  ASSERT_TRUE(inb.ok());
  auto outb = create_buffer(c, cs.size() * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "probe outputs");
  ASSERT_TRUE(outb.ok());
  const BindingSpec bindings[] = {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                  {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
  auto pipeline = create_compute_pipeline(c, bindings, brdf_probe_comp, {}, 4, "brdf probe");
  ASSERT_TRUE(pipeline.ok()) << pipeline.error().message();
  auto set = allocate_set(c, pipeline->set_layout, bindings, "brdf probe");
  ASSERT_TRUE(set.ok());
  write_buffer(c, set->set, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, inb->buffer);
  write_buffer(c, set->set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, outb->buffer);
  const uint32_t count = static_cast<uint32_t>(cs.size());
  const VkPipelineLayout pl = pipeline->layout;
  ASSERT_TRUE(c.submit_and_wait([&](VkCommandBuffer cb) {
                 vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline->pipeline);
                 vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pl, 0, 1, &set->set, 0, nullptr);
                 vkCmdPushConstants(cb, pl, VK_SHADER_STAGE_COMPUTE_BIT, 0, 4, &count);
                 vkCmdDispatch(cb, (count + 63) / 64, 1, 1);
               }).ok());
  auto bytes = read_buffer(c, outb.value(), cs.size() * 16);
  ASSERT_TRUE(bytes.ok());
  std::vector<float> gpu(cs.size() * 4);
  std::memcpy(gpu.data(), bytes->data(), gpu.size() * 4);

  size_t nonzero = 0;
  for (size_t i = 0; i < cs.size(); ++i) {
    const Case& k = cs[i];
    const float ref[4] = {wtex::brdf::lambert(k.n, k.l, k.v, k.k),
                          wtex::brdf::torrance_sparrow_simple(k.n, k.l, k.v, k.k, k.sigma),
                          wtex::brdf::torrance_sparrow_full(k.n, k.l, k.v, k.k, k.sigma, k.eta),
                          wtex::brdf::angle_between(k.n, k.l)};
    for (int t = 0; t < 4; ++t) {
      const float g = gpu[4 * i + t];
      ASSERT_TRUE(std::isfinite(g)) << "case " << i << " term " << t;
      // Relative 1e-4 plus an absolute floor: the shader's exp/atan are not
      // correctly rounded; the lobe near its cut-off changes fast with α.
      EXPECT_NEAR(g, ref[t], 2e-4f + 1e-3f * std::abs(ref[t])) << "case " << i << " term " << t;
      if (ref[t] != 0) ++nonzero;
      // The guards must agree: a guarded-out zero in C++ is zero on the GPU
      // (a GPU zero may also be an fp32 underflow the CPU kept as subnormal).
      if (t < 3 && ref[t] == 0.0f) {
        EXPECT_EQ(g, 0.0f) << "case " << i << " term " << t;
      }
      if (t < 3 && g == 0.0f) {
        EXPECT_LT(ref[t], 1e-30f) << "case " << i << " term " << t;
      }
    }
  }
  EXPECT_GT(nonzero, cs.size());  // the grid is not all guarded-out zeros
  EXPECT_EQ(c.validation_faults(), 0u);
}

}  // namespace
