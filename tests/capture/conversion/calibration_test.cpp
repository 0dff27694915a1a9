// Calibration files: accepted form, and errors that name the field.
#include <gtest/gtest.h>

#include "capture/calibration.h"

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace wtex::capture;

namespace {

nlohmann::json good() {
  return nlohmann::json::parse(R"({
    "schema": { "name": "wavetex-calibration", "version": 1 },
    "camera": {
      "intrinsics": { "fx": 600, "fy": 600, "cx": 320, "cy": 240, "width": 640, "height": 480 },
      "turntable": { "axis": [0, 1, 0], "centre": [0, 0, 0],
                     "base_pose": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0.6], [0, 0, 0, 1]] } },
    "lights": [ { "position": [0.2, -0.3, 0], "frame": "camera", "intensity": [1, 1, 1] } ],
    "source": { "method": "checkerboard", "rms_px": 0.21 } })");
}

}  // namespace

TEST(Calibration, ParsesTheDocumentedForm) {
  auto c = calibration_from_json(good(), "cal.json");
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_EQ(c->intrinsics.width, 640);
  EXPECT_DOUBLE_EQ(c->intrinsics.fx, 600);
  EXPECT_DOUBLE_EQ(c->turntable.base_pose[3][2], 0.6);  // column 3, row 2: the translation's z
  EXPECT_TRUE(c->turntable.angles_deg.empty());
  ASSERT_EQ(c->lights.size(), 1u);
  EXPECT_EQ(c->source["method"], "checkerboard");
}

TEST(Calibration, ErrorsNameTheFileAndField) {
  auto j = good();
  j["camera"]["turntable"]["base_pose"][0][0] = 2;
  auto c = calibration_from_json(j, "cal.json");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message().find("cal.json: camera.turntable.base_pose"), std::string::npos) << c.error().message();

  j = good();
  j["camera"]["intrinsics"]["fx"] = "600";
  c = calibration_from_json(j, "cal.json");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message().find("camera.intrinsics.fx"), std::string::npos) << c.error().message();

  j = good();
  j["camera"]["turntable"]["angles_deg"] = {0, 10};
  c = calibration_from_json(j, "cal.json");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message().find("--views"), std::string::npos);

  j = good();
  j["lights"] = nlohmann::json::array();
  EXPECT_FALSE(calibration_from_json(j, "cal.json").ok());

  j = good();
  j["schema"]["name"] = "wavetex-session";
  c = calibration_from_json(j, "cal.json");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().code(), wtex::ErrorCode::BadMagic);

  j = good();
  j["extra"] = 1;
  EXPECT_FALSE(calibration_from_json(j, "cal.json").ok());
}

TEST(Calibration, DocsExampleParses) {
  std::ifstream in(std::filesystem::path(WTEX_SOURCE_DIR) / "docs/session.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), {});
  const size_t marker = doc.find("<!-- calibration-example -->");
  ASSERT_NE(marker, std::string::npos);
  const size_t start = doc.find("```json\n", marker);
  const size_t end = doc.find("```", start + 8);
  ASSERT_NE(start, std::string::npos);
  auto c = calibration_from_json(nlohmann::json::parse(doc.substr(start + 8, end - start - 8)), "docs/session.md");
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_EQ(c->intrinsics.width, 640);
  EXPECT_EQ(c->lights.size(), 1u);
}
