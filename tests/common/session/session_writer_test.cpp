// SessionWriter's crash-safety: nothing at the target until finish()
// succeeds, no leftovers after a failure, careful replacement.
#include <gtest/gtest.h>

#include <fstream>

#include "common/session/session_io.h"
#include "tests/common/image/scratch_dir.h"
#include "tests/common/session/session_fixture.h"

namespace fs = std::filesystem;

namespace {

TEST(SessionWriter, AbandonedWriterLeavesNothingBehind) {
  const fs::path root = wtex_test::scratch_dir();
  const wtex::Session s = wtex_test::turntable_session();
  fs::path temp;
  {
    auto w = wtex::SessionWriter::begin(root / "out");
    ASSERT_TRUE(w.ok()) << w.error().message();
    temp = w->temp_dir();
    ASSERT_TRUE(fs::is_directory(temp));
    ASSERT_TRUE(w->add_image(s.images[0], wtex_test::test_image(0)).ok());
    EXPECT_TRUE(fs::exists(temp / s.images[0].file));
    EXPECT_FALSE(fs::exists(root / "out"));  // never visible before finish
    // No finish(): the destructor must remove everything.
  }
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_FALSE(fs::exists(root / "out"));
  EXPECT_EQ(wtex_test::entry_count(root), 0u);
}

TEST(SessionWriter, FailedFinishLeavesNoPartialFolder) {
  const fs::path root = wtex_test::scratch_dir();
  const wtex::Session s = wtex_test::turntable_session();
  {
    auto w = wtex::SessionWriter::begin(root / "out");
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE(w->write_mesh(s.mesh_file, wtex_test::tetrahedron()).ok());
    // Only 7 of the 8 images: finish() must refuse.
    for (size_t i = 0; i + 1 < s.images.size(); ++i)
      ASSERT_TRUE(w->add_image(s.images[i], wtex_test::test_image(static_cast<int>(i))).ok());
    auto st = w->finish(s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message().find("images[7].file: no such file"), std::string::npos) << st.error().message();
    EXPECT_NE(st.error().message().find((root / "out" / "session.json").string()), std::string::npos)
        << st.error().message();
  }
  EXPECT_EQ(wtex_test::entry_count(root), 0u);
}

TEST(SessionWriter, ImageSizeMismatchIsCaughtAtFinish) {
  const fs::path root = wtex_test::scratch_dir();
  const wtex::Session s = wtex_test::turntable_session();
  std::vector<wtex::ImageF> images = wtex_test::test_images(s);
  images[5] = wtex_test::test_image(5, 9, 6);
  const wtex::Mesh mesh = wtex_test::tetrahedron();
  auto st = wtex::write_session(s, root / "out", &mesh, images);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message().find("images[5] ('view_02_pol090.exr'): size 9x6 differs"), std::string::npos)
      << st.error().message();
  EXPECT_EQ(wtex_test::entry_count(root), 0u);
}

TEST(SessionWriter, ImageCountMismatchWritesNothing) {
  const fs::path root = wtex_test::scratch_dir();
  const wtex::Session s = wtex_test::turntable_session();
  std::vector<wtex::ImageF> images = wtex_test::test_images(s);
  images.pop_back();
  const wtex::Mesh mesh = wtex_test::tetrahedron();
  auto st = wtex::write_session(s, root / "out", &mesh, images);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), wtex::ErrorCode::InvalidArgument);
  EXPECT_EQ(wtex_test::entry_count(root), 0u);
}

TEST(SessionWriter, ExistingTargetNeedsOverwriteAndMustBeASession) {
  const fs::path root = wtex_test::scratch_dir();
  const wtex::Session s = wtex_test::turntable_session();
  wtex_test::write_fixture(s, root / "out");
  // Without overwrite: refused, the old session is untouched.
  auto again = wtex::SessionWriter::begin(root / "out");
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.error().message().find("already exists"), std::string::npos);
  // With overwrite: replaced in one rename.
  wtex::Session changed = s;
  changed.calibration = {{"source", "second run"}};
  const wtex::Mesh mesh = wtex_test::tetrahedron();
  wtex::SessionWriter::Options replace;
  replace.overwrite = true;
  auto st = wtex::write_session(changed, root / "out", &mesh, wtex_test::test_images(s), replace);
  ASSERT_TRUE(st.ok()) << st.error().message();
  auto loaded = wtex::load_session(root / "out");
  ASSERT_TRUE(loaded.ok());
  EXPECT_EQ(loaded->calibration["source"], "second run");
  EXPECT_EQ(wtex_test::entry_count(root), 1u);  // no ".old" or ".partial" leftovers
  // A folder that is not a session is never replaced.
  fs::create_directories(root / "precious");
  std::ofstream(root / "precious" / "thesis.tex") << "do not delete";
  auto refused = wtex::SessionWriter::begin(root / "precious", replace);
  ASSERT_FALSE(refused.ok());
  EXPECT_TRUE(fs::exists(root / "precious" / "thesis.tex"));
}

TEST(SessionWriter, PathsMustStayInsideTheSession) {
  const fs::path root = wtex_test::scratch_dir();
  auto w = wtex::SessionWriter::begin(root / "out");
  ASSERT_TRUE(w.ok());
  EXPECT_FALSE(w->path_for("../escape.exr").ok());
  EXPECT_FALSE(w->path_for("/abs/path.exr").ok());
  auto nested = w->path_for("truth/deep/file.exr");
  ASSERT_TRUE(nested.ok());
  EXPECT_TRUE(fs::is_directory(nested->parent_path()));
}

TEST(SessionWriter, MovedWriterOwnsTheFolder) {
  const fs::path root = wtex_test::scratch_dir();
  auto w = wtex::SessionWriter::begin(root / "out");
  ASSERT_TRUE(w.ok());
  const fs::path temp = w->temp_dir();
  {
    wtex::SessionWriter moved = std::move(w.value());
    EXPECT_EQ(moved.temp_dir(), temp);
    EXPECT_TRUE(fs::exists(temp));
  }
  EXPECT_FALSE(fs::exists(temp));
}

}  // namespace
