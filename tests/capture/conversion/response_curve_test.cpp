// Linearization: the exact sRGB curve by default, tabulated curves from a
// file, and their validation.
#include <gtest/gtest.h>

#include <cmath>

#include "capture/response_curve.h"

using namespace wtex::capture;

TEST(ResponseCurve, SrgbIsTheIecCurve) {
  const ResponseCurve r = ResponseCurve::srgb();
  // IEC 61966-2-1: ((V + 0.055) / 1.055)^2.4 above 0.04045, V / 12.92 below.
  EXPECT_NEAR(r.to_linear(0, 0.75f), std::pow((0.75 + 0.055) / 1.055, 2.4), 1e-6);
  EXPECT_NEAR(r.to_linear(1, 0.02f), 0.02 / 12.92, 1e-7);
  EXPECT_FLOAT_EQ(r.to_linear(2, 1.3f), 1.0f);   // beyond the top code: clamped
  EXPECT_FLOAT_EQ(r.to_linear(2, -0.2f), 0.0f);  // below black: clamped
}

TEST(ResponseCurve, LinearizeCountsClippedPixels) {
  wtex::ImageF img(2, 1, 3, 0.5f);
  img.at(1, 0, 2) = 1.02f;
  const size_t clipped = ResponseCurve::srgb().linearize(&img);
  EXPECT_EQ(clipped, 1u);
  EXPECT_NEAR(img.at(0, 0, 0), std::pow((0.5 + 0.055) / 1.055, 2.4), 1e-6);
  EXPECT_FLOAT_EQ(img.at(1, 0, 2), 1.0f);
}

TEST(ResponseCurve, TableInterpolatesPerChannel) {
  const nlohmann::json j = {{"schema", {{"name", "wavetex-response"}, {"version", 1}}},
                            {"linear", {{0.0, 1.0, 4.0}, {0.0, 0.5, 1.0}, {0.1, 0.1, 0.2}}}};
  auto r = ResponseCurve::from_json(j, "resp.json");
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_NEAR(r->to_linear(0, 0.75f), 2.5, 1e-6);  // halfway between samples 1 (1.0) and 2 (4.0)
  EXPECT_NEAR(r->to_linear(1, 0.25f), 0.25, 1e-6);
  EXPECT_NEAR(r->to_linear(2, 1.0f), 0.2, 1e-6);
  EXPECT_EQ(r->describe()["kind"], "table");
}

TEST(ResponseCurve, BadTablesAreRefusedWithTheField) {
  const nlohmann::json schema = {{"name", "wavetex-response"}, {"version", 1}};
  auto dec = ResponseCurve::from_json({{"schema", schema}, {"linear", {0.0, 0.5, 0.4}}}, "r.json");
  ASSERT_FALSE(dec.ok());
  EXPECT_NE(dec.error().message().find("r.json: linear[2]"), std::string::npos) << dec.error().message();
  auto one = ResponseCurve::from_json({{"schema", schema}, {"linear", {0.0}}}, "r.json");
  ASSERT_FALSE(one.ok());
  auto two = ResponseCurve::from_json({{"schema", schema}, {"linear", {{0.0, 1.0}, {0.0, 1.0}}}}, "r.json");
  ASSERT_FALSE(two.ok());
  auto magic = ResponseCurve::from_json({{"schema", {{"name", "other"}, {"version", 1}}}, {"linear", {0, 1}}}, "r.json");
  ASSERT_FALSE(magic.ok());
  EXPECT_EQ(magic.error().code(), wtex::ErrorCode::BadMagic);
  auto missing = ResponseCurve::load("/nonexistent/response.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("/nonexistent/response.json"), std::string::npos);
}
