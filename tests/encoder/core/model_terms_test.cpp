// ModelTerms: the residual blocks built from the held albedo-free terms are
// bit for bit the ones built by evaluating the model at every sample, for
// any albedo; a store on disk holds none.
#include <gtest/gtest.h>

#include <cstring>

#include "encoder/core/disk_sample_store.h"
#include "encoder/core/model_fit.h"
#include "encoder/core/model_terms.h"
#include "encoder/core/residual_blocks.h"
#include "tests/support/fitted_sphere.h"

namespace wtex::encoder {
namespace {

using wtex_test::FittedSphere;

// A 64-pixel sphere on a 6-step turntable, m = 4, fitted once.
const FittedSphere& sphere() {
  static FittedSphere s = [] {
    return wtex_test::simulate_fitted_sphere(
        "wtex_model_terms_test", wtex_test::SphereSceneSize{.pixels = 64, .views = 6, .step_deg = 60}, 4);
  }();
  return s;
}

ResidualContext residual_of(const FittedSphere& s, const std::vector<glm::vec3>& albedo) {
  ResidualContext r;
  r.setup = &s.session->setup;
  r.albedo = &albedo;
  r.lobe = s.model.lobe;
  return r;
}

TEST(ModelTerms, HeldTermsGiveTheBitsOfTheEvaluatedModelForAnyAlbedo) {
  const FittedSphere& s = sphere();
  ASSERT_GT(s.model.lobe.ks.x, 0.0f);  // a lobe, so the terms have a specular part
  const SampleStore& samples = s.session->samples();
  std::vector<glm::vec3> albedo = s.model.albedo;
  ResidualContext evaluated = residual_of(s, albedo);
  const ModelTerms terms = ModelTerms::build(evaluated, samples, {0, samples.face_count()}, 2).value();
  ASSERT_TRUE(terms.held());
  EXPECT_EQ(terms.bytes(), samples.valid_samples() * sizeof(SampleTerms));
  ResidualContext held = evaluated;
  held.terms = &terms;
  // Two albedos: the fitted one and a coarser one, as the byte split's steps.
  for (int variant = 0; variant < 2; ++variant) {
    if (variant == 1)
      for (glm::vec3& a : albedo) a = glm::round(a * 8.0f) / 8.0f;
    size_t compared = 0;
    for (size_t f = 0; f < samples.face_count(); ++f) {
      if (!samples.face_observed(f)) continue;
      std::vector<float> want[3], got[3];
      std::vector<uint8_t> want_present, got_present;
      ASSERT_TRUE(build_face_blocks(evaluated, samples, f, want, want_present).ok());
      ASSERT_TRUE(build_face_blocks(held, samples, f, got, got_present).ok());
      EXPECT_EQ(want_present, got_present);
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(want[c].size(), got[c].size());
        // memcmp: the same bits, not just equal values.
        EXPECT_EQ(0, std::memcmp(want[c].data(), got[c].data(), want[c].size() * sizeof(float))) << "face " << f;
      }
      ++compared;
    }
    EXPECT_GT(compared, 0u);
  }
}

TEST(ModelTerms, NoneAreHeldForTheInputOrForAStoreOnDisk) {
  const FittedSphere& s = sphere();
  const SampleStore& samples = s.session->samples();
  ResidualContext input = residual_of(s, s.model.albedo);
  input.content = BlockContent::Input;
  EXPECT_FALSE(ModelTerms::build(input, samples, {0, samples.face_count()}, 1).value().held());

  auto disk = DiskSampleStore::create(wtex_test::process_scratch("wtex_model_terms_disk"), samples.face_count());
  ASSERT_TRUE(disk.ok()) << disk.error().message();
  for (size_t f = 0; f < samples.face_count(); ++f) {
    std::vector<CachedSample> face;
    ASSERT_TRUE(samples.visit(f, [&](const CachedSample& c) { face.push_back(c); }).ok());
    ASSERT_TRUE(disk.value()->write_face(f, face).ok());
  }
  EXPECT_FALSE(ModelTerms::build(residual_of(s, s.model.albedo), *disk.value(), {0, samples.face_count()}, 1)
                   .value()
                   .held());
}

}  // namespace
}  // namespace wtex::encoder
