#include <gtest/gtest.h>

#include "common/session/session_io.h"
#include "session_fixture.h"

TEST(SessionLights, FalloffDefaultsToNoneAndRoundTrips) {
  wtex::Session s = wtex_test::turntable_session();
  ASSERT_FALSE(s.lights.empty());
  EXPECT_EQ(s.lights[0].falloff, wtex::LightFalloff::None);
  s.lights[0].falloff = wtex::LightFalloff::InverseSquare;
  auto back = wtex::session_from_json(wtex::session_to_json(s), "falloff round trip");
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->lights[0].falloff, wtex::LightFalloff::InverseSquare);
  nlohmann::json j = wtex::session_to_json(s);
  j["lights"][0].erase("falloff");
  auto defaulted = wtex::session_from_json(j, "no falloff");
  ASSERT_TRUE(defaulted.ok()) << defaulted.error().message();
  EXPECT_EQ(defaulted->lights[0].falloff, wtex::LightFalloff::None);
}

TEST(SessionLights, UnknownFalloffNamesTheField) {
  nlohmann::json j = wtex::session_to_json(wtex_test::turntable_session());
  j["lights"][0]["falloff"] = "cubic";
  auto s = wtex::session_from_json(j, "session.json");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find("lights[0].falloff"), std::string::npos) << s.error().message();
  EXPECT_NE(s.error().message().find("cubic"), std::string::npos);
}
