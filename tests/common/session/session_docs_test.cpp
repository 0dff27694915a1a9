// docs/session.md must match the code: its examples are parsed and validated
// by the real loader.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "common/session/session_io.h"
#include "common/tensor/npy.h"
#include "tests/common/image/scratch_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The ```json block that follows "<!-- session-example: NAME -->".
std::string example(const std::string& name) {
  std::ifstream in(fs::path(WTEX_SOURCE_DIR) / "docs/session.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), {});
  const std::string marker = "<!-- session-example: " + name + " -->";
  const size_t at = doc.find(marker);
  if (at == std::string::npos) return {};
  const size_t open = doc.find("```json\n", at);
  const size_t close = doc.find("\n```", open + 8);
  if (open == std::string::npos || close == std::string::npos) return {};
  return doc.substr(open + 8, close - open - 8);
}

// Creates an empty placeholder for every file the session names, so that
// validate_session (which checks presence, not content) can run.
void touch(const fs::path& dir, const std::string& rel) {
  fs::create_directories((dir / rel).parent_path());
  std::ofstream(dir / rel) << "";
}

// Parses an image-session example and validates it in a folder holding an
// empty placeholder for every file it names.
wtex::Result<wtex::Session> validated_image_example(const std::string& name) {
  const std::string text = example(name);
  const std::string what = "docs/session.md " + name + " example";
  if (text.empty()) return wtex::make_error(wtex::ErrorCode::NotFound, what + " not found");
  auto s = wtex::session_from_json(json::parse(text), what);
  if (!s) return s;
  const fs::path dir = wtex_test::scratch_dir();
  touch(dir, s->mesh_file);
  for (const auto& e : s->images) touch(dir, e.file);
  if (s->ground_truth) {
    if (!s->ground_truth->albedo_file.empty()) touch(dir, s->ground_truth->albedo_file);
    for (const auto& f : s->ground_truth->noise_free_images) touch(dir, f);
  }
  if (auto st = wtex::validate_session(*s, dir, what); !st.ok()) return st.error();
  return s;
}

TEST(SessionDocs, ImageExampleIsValid) {
  auto s = validated_image_example("image");
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ(wtex::view_count(*s->camera), 3u);
  // The documented convention: the turntable centre lands on the optical
  // axis in front of the camera (z > 0, x = y = 0) in every view.
  for (size_t v = 0; v < 3; ++v) {
    const glm::dvec4 c = wtex::view_pose(*s->camera, v).value() *
                         glm::dvec4(s->camera->turntable->centre, 1.0);
    EXPECT_NEAR(c.x, 0.0, 1e-9);
    EXPECT_NEAR(c.y, 0.0, 1e-9);
    EXPECT_GT(c.z, 0.0);
  }
  // Round trip through the writer's JSON form loses nothing.
  auto again = wtex::session_from_json(wtex::session_to_json(*s), "again");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(wtex::session_to_json(*again), wtex::session_to_json(*s));
}

TEST(SessionDocs, TwoAxisImageExampleIsValid) {
  auto s = validated_image_example("image-2d");
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ(wtex::grid_point_count(*s), 4u);
  EXPECT_EQ(s->images[6].indices, (std::vector<int>{1, 1}));
}

TEST(SessionDocs, TexelExampleIsValid) {
  const std::string text = example("texel");
  ASSERT_FALSE(text.empty()) << "example not found in docs/session.md";
  auto s = wtex::session_from_json(json::parse(text), "docs/session.md texel example");
  ASSERT_TRUE(s.ok()) << s.error().message();
  const fs::path dir = wtex_test::scratch_dir();
  wtex::Shape shape(s->texel->shape.begin(), s->texel->shape.end());
  ASSERT_TRUE(wtex::write_npy(dir / s->texel->file, wtex::Tensor<float>(shape)).ok());
  auto st = wtex::validate_session(*s, dir, "docs/session.md texel example");
  EXPECT_TRUE(st.ok()) << st.error().message();
}

}  // namespace
