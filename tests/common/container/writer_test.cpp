// The writer goes through a temporary file and a rename: it leaves no temp
// file behind, and a failed write keeps the previous file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "common/container/container_reader.h"
#include "common/container/container_writer.h"
#include "sample_container.h"

namespace fs = std::filesystem;
namespace wc = wtex::container;

namespace {

size_t entries_in(const fs::path& dir) { return std::distance(fs::directory_iterator(dir), fs::directory_iterator()); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(ContainerWriter, WritesOneFileAndNoTemporary) {
  auto dir = wtex_test::scratch_dir("writer_clean");
  ASSERT_TRUE(wc::write_container(dir / "a.wtex", wtex_test::make_sample_contents()).ok());
  EXPECT_EQ(entries_in(dir), 1u);
  EXPECT_TRUE(wc::read_container(dir / "a.wtex").ok());
  // The streaming writer gives the same bytes as build().
  auto w = wc::make_writer(wtex_test::make_sample_contents());
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE(w->write(dir / "b.wtex").ok());
  EXPECT_EQ(slurp(dir / "a.wtex"), slurp(dir / "b.wtex"));
  EXPECT_EQ(entries_in(dir), 2u);
}

TEST(ContainerWriter, MissingDirectoryIsNamedIoError) {
  auto st = wc::write_container("/nonexistent-dir/x.wtex", wtex_test::make_sample_contents());
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), wtex::ErrorCode::Io);
  EXPECT_NE(st.error().message().find("/nonexistent-dir/x.wtex"), std::string::npos);
}

TEST(ContainerWriter, FailedWriteKeepsPreviousFile) {
  auto dir = wtex_test::scratch_dir("writer_keep");
  const fs::path target = dir / "obj.wtex";
  wc::ContainerContents old_contents = wtex_test::make_sample_contents();
  ASSERT_TRUE(wc::write_container(target, old_contents).ok());
  const std::string before = slurp(target);

  // Block the temporary file's path with a directory, so open() fails the way
  // a read-only directory would (this also works as root, which ignores modes).
  const fs::path temp = target.string() + ".tmp." + std::to_string(::getpid());
  fs::create_directory(temp);
  wc::ContainerContents new_contents = wtex_test::make_sample_contents(wtex_test::Storage::Paper);
  auto st = wc::write_container(target, new_contents);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), wtex::ErrorCode::Io);
  EXPECT_EQ(slurp(target), before);
  std::error_code ec;
  fs::remove(temp, ec);
  EXPECT_EQ(entries_in(dir), 1u);
}

TEST(ContainerWriter, InvalidContentsNeverTouchTheDisk) {
  auto dir = wtex_test::scratch_dir("writer_invalid");
  const fs::path target = dir / "obj.wtex";
  ASSERT_TRUE(wc::write_container(target, wtex_test::make_sample_contents()).ok());
  const std::string before = slurp(target);

  wc::ContainerContents bad = wtex_test::make_sample_contents();
  bad.mesh.indices[4] = 99;  // a section-level error
  auto st = wc::write_container(target, bad);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), wtex::ErrorCode::OutOfBounds);

  bad = wtex_test::make_sample_contents();
  bad.atlas.patch_size = 2;  // a cross-section error: blocks are 4x4
  st = wc::write_container(target, bad);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), wtex::ErrorCode::InvalidData);
  EXPECT_NE(st.error().message().find("obj.wtex"), std::string::npos);

  bad = wtex_test::make_sample_contents();
  bad.coefficients->blocks[0].values[0] = std::nanf("");
  st = wc::write_container(target, bad);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), wtex::ErrorCode::InvalidArgument);

  bad = wtex_test::make_sample_contents();
  bad.coefficients->blocks[1].indices[2] = bad.coefficients->blocks[1].indices[0];
  st = wc::write_container(target, bad);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code(), wtex::ErrorCode::InvalidArgument);
  EXPECT_NE(st.error().message().find("repeats a position"), std::string::npos);

  EXPECT_EQ(slurp(target), before);
  EXPECT_EQ(entries_in(dir), 1u);
}
