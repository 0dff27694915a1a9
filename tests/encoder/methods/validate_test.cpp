// validate(): every option no session can make valid is refused before any
// work, with InvalidArgument naming the option; make_method() builds each
// method.
#include <gtest/gtest.h>

#include <functional>

#include "encoder/methods/make_method.h"

namespace wtex::encoder {
namespace {

struct Refusal {
  std::string what;  // a substring the message must contain
  std::function<void(EncodeOptions&)> change;
};

TEST(Validate, TheDefaultsOfEveryMethodAreValid) {
  for (MethodId m : {MethodId::WaveletTexture, MethodId::ModelOnly, MethodId::ImageBased, MethodId::EigenTexture,
                     MethodId::Jpeg2000}) {
    EncodeOptions o;
    o.method = m;
    const Status s = validate(o);
    EXPECT_TRUE(s.ok()) << method_name(m) << ": " << s.error().message();
  }
}

TEST(Validate, RefusesEveryInvalidCombinationByName) {
  using K = Budget::Kind;
  const std::vector<Refusal> refusals = {
      {"--ratio must be positive", [](EncodeOptions& o) { o.budget = {K::Ratio, 0}; }},
      {"--ratio must be positive", [](EncodeOptions& o) { o.budget = {K::Ratio, -3}; }},
      {"--ratio must be positive", [](EncodeOptions& o) { o.budget = {K::Ratio, std::nan("")}; }},
      {"--psnr must be between 0 and 200", [](EncodeOptions& o) { o.budget = {K::Psnr, 250}; }},
      {"--coefficients must be a count", [](EncodeOptions& o) { o.budget = {K::Coefficients, -5}; }},
      {"--patch-size", [](EncodeOptions& o) { o.sampling.patch_size = 1; }},
      {"--levels", [](EncodeOptions& o) { o.transform.levels = -1; }},
      {"--albedo-step", [](EncodeOptions& o) { o.search.albedo_step = -0.1f; }},
      {"--size-tolerance", [](EncodeOptions& o) { o.search.size_tolerance = 0; }},
      {"--psnr-tolerance", [](EncodeOptions& o) { o.search.psnr_tolerance_db = 0; }},
      {"--compact-step must be in (0, 2]", [](EncodeOptions& o) { o.search.compact_step_factor = 0; }},
      {"--compact-step must be in (0, 2]", [](EncodeOptions& o) { o.search.compact_step_factor = 2.5; }},
      {"--threads", [](EncodeOptions& o) { o.threads = -1; }},
      {"model-only stores no coefficients",
       [](EncodeOptions& o) {
         o.method = MethodId::ModelOnly;
         o.budget = {K::Psnr, 40};
       }},
      {"model-only stores no coefficients",
       [](EncodeOptions& o) {
         o.method = MethodId::ModelOnly;
         o.budget = {K::Coefficients, 10};
       }},
      {"eigen-texture has no paper storage",
       [](EncodeOptions& o) {
         o.method = MethodId::EigenTexture;
         o.storage = Storage::Paper;
       }},
      {"jpeg2000 has no paper storage",
       [](EncodeOptions& o) {
         o.method = MethodId::Jpeg2000;
         o.storage = Storage::Paper;
       }},
      {"eigen-texture takes its budget as --ratio or --coefficients",
       [](EncodeOptions& o) {
         o.method = MethodId::EigenTexture;
         o.budget = {K::Psnr, 40};
       }},
      {"jpeg2000 takes its budget as --ratio",
       [](EncodeOptions& o) {
         o.method = MethodId::Jpeg2000;
         o.budget = {K::Coefficients, 100};
       }},
  };
  for (const Refusal& r : refusals) {
    EncodeOptions o;
    r.change(o);
    const Status s = validate(o);
    ASSERT_FALSE(s.ok()) << r.what;
    EXPECT_EQ(s.error().code(), ErrorCode::InvalidArgument) << r.what;
    EXPECT_NE(s.error().detail().find(r.what), std::string::npos) << s.error().detail();
  }
}

TEST(MakeMethod, BuildsEveryMethodAndKnowsWhichFitAModel) {
  const std::vector<std::pair<MethodId, bool>> fits = {{MethodId::WaveletTexture, true},
                                                       {MethodId::ModelOnly, true},
                                                       {MethodId::ImageBased, false},
                                                       {MethodId::EigenTexture, false},
                                                       {MethodId::Jpeg2000, false}};
  for (auto [m, fits_model] : fits) {
    EncodeOptions o;
    o.method = m;
    const auto method = make_method(o);
    ASSERT_NE(method, nullptr) << method_name(m);
    EXPECT_EQ(method->fits_model(), fits_model) << method_name(m);
  }
}

}  // namespace
}  // namespace wtex::encoder
