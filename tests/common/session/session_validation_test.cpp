// Every validation rule of docs/session.md: the error names session.json
// (with its folder) and the JSON field.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>

#include "common/image/exr_io.h"
#include "common/image/png_io.h"
#include "common/session/session_io.h"
#include "tests/common/image/scratch_dir.h"
#include "tests/common/session/session_fixture.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

class SessionValidation : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = wtex_test::scratch_dir() / "session";
    wtex_test::write_fixture(wtex_test::turntable_session(), dir_);
  }

  // load_session must fail with `code`, and the message must start with
  // "<dir>/session.json: <field>: " and contain `fragment`.
  void expect_error(wtex::ErrorCode code, const std::string& field, const std::string& fragment) {
    auto s = wtex::load_session(dir_);
    ASSERT_FALSE(s.ok()) << "loaded, but expected an error at " << field;
    const std::string msg = s.error().message();
    EXPECT_EQ(s.error().code(), code) << msg;
    // WTEX_SHOW_ERRORS=1 prints every message, to review their wording.
    if (std::getenv("WTEX_SHOW_ERRORS")) std::printf("  %s\n", msg.c_str());
    const std::string prefix = (dir_ / "session.json").string() + ": " + field + ": ";
    EXPECT_NE(msg.find(prefix), std::string::npos) << "want prefix '" << prefix << "' in: " << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << "want '" << fragment << "' in: " << msg;
  }

  void edit(const std::function<void(json&)>& fn) { wtex_test::edit_json(dir_, fn); }

  fs::path dir_;
};

TEST_F(SessionValidation, FixtureIsValid) { ASSERT_TRUE(wtex::load_session(dir_).ok()); }

TEST_F(SessionValidation, MissingImageFile) {
  fs::remove(dir_ / "view_01_pol090.exr");
  expect_error(wtex::ErrorCode::NotFound, "images[3].file", "no such file 'view_01_pol090.exr'");
}

TEST_F(SessionValidation, MissingMeshFile) {
  fs::remove(dir_ / "mesh.gltf");
  expect_error(wtex::ErrorCode::NotFound, "mesh", "no such file 'mesh.gltf'");
}

TEST_F(SessionValidation, ImageCountDoesNotCoverTheGrid) {
  // Drop both images of view 1: grid point turntable_deg[1] has none.
  edit([](json& j) {
    j["images"].erase(3);
    j["images"].erase(2);
  });
  expect_error(wtex::ErrorCode::InvalidData, "images", "no image at (turntable_deg[1])");
}

TEST_F(SessionValidation, FewerThanTwoPolarizerAnglesAtAGridPoint) {
  // Both images of view 2 at 0 deg (different exposures, so not duplicates).
  edit([](json& j) {
    j["images"][5]["polarizer_deg"] = 0;
    j["images"][5]["exposure"] = 7.0;
  });
  expect_error(wtex::ErrorCode::InvalidData, "images[4]", "1 distinct polarizer angle(s)");
}

TEST_F(SessionValidation, DuplicateImage) {
  edit([](json& j) { j["images"][5]["polarizer_deg"] = 0; });
  expect_error(wtex::ErrorCode::InvalidData, "images[5]", "duplicates an earlier image");
}

TEST_F(SessionValidation, AxisIndexOutOfRange) {
  edit([](json& j) { j["images"][2]["indices"] = {9}; });
  expect_error(wtex::ErrorCode::OutOfBounds, "images[2].indices[0]", "out of range for axis 'turntable_deg'");
}

TEST_F(SessionValidation, WrongNumberOfIndices) {
  edit([](json& j) { j["images"][0]["indices"] = {0, 0}; });
  expect_error(wtex::ErrorCode::InvalidData, "images[0].indices", "2 values for 1 axes");
}

TEST_F(SessionValidation, ViewOutOfRange) {
  edit([](json& j) { j["images"][1]["view"] = 4; });
  expect_error(wtex::ErrorCode::OutOfBounds, "images[1].view", "4 camera views");
}

TEST_F(SessionValidation, LightOutOfRange) {
  edit([](json& j) { j["images"][1]["lights"] = {3}; });
  expect_error(wtex::ErrorCode::OutOfBounds, "images[1].lights[0]", "out of range");
}

TEST_F(SessionValidation, StringWhereANumberBelongs) {
  edit([](json& j) { j["images"][0]["exposure"] = "fast"; });
  expect_error(wtex::ErrorCode::InvalidData, "images[0].exposure", "expected a number, got string");
}

TEST_F(SessionValidation, FractionWhereAnIntegerBelongs) {
  edit([](json& j) { j["camera"]["intrinsics"]["width"] = 8.5; });
  expect_error(wtex::ErrorCode::InvalidData, "camera.intrinsics.width", "expected an integer");
}

TEST_F(SessionValidation, NonPositiveExposure) {
  edit([](json& j) { j["images"][6]["exposure"] = 0; });
  expect_error(wtex::ErrorCode::InvalidData, "images[6].exposure", "> 0");
}

TEST_F(SessionValidation, UnknownSchemaVersion) {
  edit([](json& j) { j["schema"]["version"] = 2; });
  expect_error(wtex::ErrorCode::UnsupportedVersion, "schema.version", "version 2 is not supported");
}

TEST_F(SessionValidation, WrongSchemaName) {
  edit([](json& j) { j["schema"]["name"] = "something-else"; });
  expect_error(wtex::ErrorCode::BadMagic, "schema.name", "is not 'wavetex-session'");
}

TEST_F(SessionValidation, MissingRequiredField) {
  edit([](json& j) { j.erase("axes"); });
  expect_error(wtex::ErrorCode::NotFound, "axes", "required field is missing");
}

TEST_F(SessionValidation, UnknownFieldIsATypo) {
  edit([](json& j) { j["images"][0]["exposre"] = 1.0; });
  expect_error(wtex::ErrorCode::InvalidData, "images[0].exposre", "unknown field");
}

TEST_F(SessionValidation, UnknownKind) {
  edit([](json& j) { j["kind"] = "video"; });
  expect_error(wtex::ErrorCode::InvalidData, "kind", "unknown kind 'video'");
}

TEST_F(SessionValidation, BothPosesAndTurntable) {
  edit([](json& j) {
    j["camera"]["poses"] = json::array({json::array({{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}})});
  });
  expect_error(wtex::ErrorCode::InvalidData, "camera", "exactly one of 'poses'");
}

TEST_F(SessionValidation, NonRigidPose) {
  edit([](json& j) { j["camera"]["turntable"]["base_pose"][0][0] = 2.0; });
  expect_error(wtex::ErrorCode::InvalidData, "camera.turntable.base_pose", "not a rotation");
}

TEST_F(SessionValidation, ZeroTurntableAxis) {
  edit([](json& j) { j["camera"]["turntable"]["axis"] = {0, 0, 0}; });
  expect_error(wtex::ErrorCode::InvalidData, "camera.turntable.axis", "non-zero");
}

TEST_F(SessionValidation, BadLightFrame) {
  edit([](json& j) { j["lights"][0]["frame"] = "world"; });
  expect_error(wtex::ErrorCode::InvalidData, "lights[0].frame", "unknown frame 'world'");
}

TEST_F(SessionValidation, FileEscapingTheSessionFolder) {
  edit([](json& j) { j["images"][0]["file"] = "../elsewhere.exr"; });
  expect_error(wtex::ErrorCode::InvalidData, "images[0].file", "must not leave the session folder");
}

TEST_F(SessionValidation, PngWithoutTransferFunction) {
  edit([](json& j) {
    j["images"][0]["file"] = "a.png";
    j["images"][0].erase("transfer");
  });
  expect_error(wtex::ErrorCode::NotFound, "images[0].transfer", "required field is missing");
}

TEST_F(SessionValidation, DuplicateAxisName) {
  edit([](json& j) {
    j["axes"].push_back(j["axes"][0]);
    for (auto& e : j["images"]) e["indices"].push_back(0);
  });
  expect_error(wtex::ErrorCode::InvalidData, "axes[1].name", "duplicate axis name");
}

TEST_F(SessionValidation, NotJsonAtAll) {
  std::ofstream(dir_ / "session.json") << "{ \"schema\": ";
  auto s = wtex::load_session(dir_);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message().find((dir_ / "session.json").string() + ": not valid JSON"), std::string::npos)
      << s.error().message();
}

TEST_F(SessionValidation, MissingSessionJson) {
  fs::remove(dir_ / "session.json");
  auto s = wtex::load_session(dir_);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code(), wtex::ErrorCode::NotFound);
  EXPECT_NE(s.error().message().find("session.json"), std::string::npos);
}

// "/images/3/file" -> "images[3].file": the loader's field-path notation.
std::string pointer_to_field(const std::string& pointer) {
  std::string out;
  size_t pos = 1;
  while (pos <= pointer.size()) {
    const size_t next = pointer.find('/', pos);
    const std::string token = pointer.substr(pos, next == std::string::npos ? std::string::npos : next - pos);
    const bool index = !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
    out += index ? "[" + token + "]" : (out.empty() ? "" : ".") + token;
    if (next == std::string::npos) break;
    pos = next + 1;
  }
  return out;
}

TEST_F(SessionValidation, EveryFieldWithTheWrongTypeIsNamed) {
  std::ifstream in(dir_ / "session.json");
  const json original = json::parse(in);
  const json flat = original.flatten();
  size_t checked = 0;
  for (auto it = flat.begin(); it != flat.end(); ++it) {
    const std::string pointer = it.key();
    if (pointer.rfind("/calibration", 0) == 0) continue;  // free-form by design
    json broken = original;
    // A string where anything else belongs, a number where a string belongs.
    broken[json::json_pointer(pointer)] = it.value().is_string() ? json(7) : json("oops");
    std::ofstream(dir_ / "session.json") << broken.dump();
    auto s = wtex::load_session(dir_);
    ASSERT_FALSE(s.ok()) << "accepted a wrong type at " << pointer;
    const std::string want = (dir_ / "session.json").string() + ": " + pointer_to_field(pointer) + ": ";
    EXPECT_NE(s.error().message().find(want), std::string::npos)
        << "want '" << want << "' in: " << s.error().message();
    ++checked;
  }
  EXPECT_GT(checked, 80u);  // every image field, camera, lights, axes, schema
}

// Checks that happen when an image is decoded.

TEST_F(SessionValidation, ImageSizeDiffersFromTheCamera) {
  ASSERT_TRUE(wtex::write_exr(wtex_test::test_image(0, 5, 5), dir_ / "view_02_pol000.exr").ok());
  auto s = wtex::load_session(dir_);
  ASSERT_TRUE(s.ok()) << s.error().message();
  auto img = wtex::load_session_image(*s, 4);
  ASSERT_FALSE(img.ok());
  const std::string msg = img.error().message();
  EXPECT_NE(msg.find((dir_ / "session.json").string() + ": images[4] ('view_02_pol000.exr')"), std::string::npos) << msg;
  EXPECT_NE(msg.find("size 5x5 differs from the camera's 8x6"), std::string::npos) << msg;
}

TEST_F(SessionValidation, CorruptImageIsCaughtAtLoadNamingTheEntry) {
  // Pixel-level checks (NaN/Inf, OpenEXR errors) run when an image is
  // decoded; the EXR tests cover NaN itself. Here: a truncated file.
  std::ifstream in(dir_ / "view_00_pol000.exr", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir_ / "view_00_pol000.exr", std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  auto s = wtex::load_session(dir_);
  ASSERT_TRUE(s.ok());
  auto img = wtex::load_session_image(*s, 0);
  ASSERT_FALSE(img.ok());
  EXPECT_NE(img.error().message().find("images[0] ('view_00_pol000.exr')"), std::string::npos)
      << img.error().message();
}

TEST_F(SessionValidation, PngBitDepthDiffersFromTheDeclaration) {
  ASSERT_TRUE(wtex::write_png(wtex_test::test_image(0), dir_ / "p.png", 8, wtex::TransferFunction::Srgb).ok());
  edit([](json& j) {
    j["images"][0]["file"] = "p.png";
    j["images"][0]["transfer"] = "srgb";
    j["images"][0]["bit_depth"] = 16;
  });
  auto s = wtex::load_session(dir_);
  ASSERT_TRUE(s.ok()) << s.error().message();
  auto img = wtex::load_session_image(*s, 0);
  ASSERT_FALSE(img.ok());
  EXPECT_NE(img.error().message().find("8-bit but bit_depth says 16"), std::string::npos) << img.error().message();
}

}  // namespace
