// Sessions over grids of any rank (docs/session.md, "axes" and rule 7):
// loading keeps one index per axis, and every way the images can fail to
// form the grid is a named InvalidData/LimitExceeded error before any work.
#include <gtest/gtest.h>

#include "common/session/session_io.h"
#include "tests/common/image/scratch_dir.h"
#include "tests/common/session/session_fixture.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

class SessionGrid : public ::testing::Test {
 protected:
  void write(const std::vector<size_t>& sizes) {
    dir_ = wtex_test::scratch_dir() / "session";
    wtex_test::write_fixture(wtex_test::grid_session(sizes), dir_);
  }
  void edit(const std::function<void(json&)>& fn) { wtex_test::edit_json(dir_, fn); }

  // load_session fails with `code`; the message names session.json, `field`
  // and contains `fragment`.
  void expect_error(wtex::ErrorCode code, const std::string& field, const std::string& fragment) {
    auto s = wtex::load_session(dir_);
    ASSERT_FALSE(s.ok()) << "loaded, but expected an error at " << field;
    const std::string msg = s.error().message();
    EXPECT_EQ(s.error().code(), code) << msg;
    EXPECT_NE(msg.find((dir_ / "session.json").string() + ": " + field + ": "), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << "want '" << fragment << "' in: " << msg;
  }

  fs::path dir_;
};

TEST_F(SessionGrid, TwoAxisSessionLoadsWithOneIndexPerAxis) {
  write({3, 2});
  auto s = wtex::load_session(dir_);
  ASSERT_TRUE(s.ok()) << s.error().message();
  ASSERT_EQ(s->axes.size(), 2u);
  EXPECT_EQ(wtex::grid_point_count(*s), 6u);
  ASSERT_EQ(s->images.size(), 12u);
  // Flat order, last axis fastest: image 2k is grid point k.
  EXPECT_EQ(s->images[6].indices, (std::vector<int>{1, 1}));
  EXPECT_EQ(s->images[6].lights, (std::vector<int>{1}));
  EXPECT_EQ(wtex::grid_point_index(*s, s->images[6].indices), 3u);
}

TEST_F(SessionGrid, ThreeAxisSessionLoads) {
  write({2, 2, 3});
  auto s = wtex::load_session(dir_);
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ(wtex::grid_point_count(*s), 12u);
  EXPECT_EQ(s->images.back().indices, (std::vector<int>{1, 1, 2}));
}

TEST_F(SessionGrid, MissingTupleIsNamed) {
  write({3, 2});
  // Grid point (1, 0) is flat index 2: images 4 and 5.
  edit([](json& j) {
    j["images"].erase(5);
    j["images"].erase(4);
  });
  expect_error(wtex::ErrorCode::InvalidData, "images",
               "10 images cover 5 of the 6 grid points; no image at (turntable_deg[1], lamp[0])");
}

TEST_F(SessionGrid, DuplicateTupleIsNamedWithTheEarlierImage) {
  write({3, 2});
  // images[7] is (1, 1) at 90 degrees; make it (1, 0) at 90 degrees, which
  // images[5] already is (same view and lamp, so only the duplicate is wrong).
  edit([](json& j) {
    j["images"][7]["indices"] = {1, 0};
    j["images"][7]["lights"] = {0};
  });
  expect_error(wtex::ErrorCode::InvalidData, "images[7]",
               "duplicates an earlier image: images[5] has the same index tuple (turntable_deg[1], lamp[0])");
}

TEST_F(SessionGrid, ExposureBracketingIsNotADuplicate) {
  write({2, 2});
  edit([](json& j) {
    json extra = j["images"][0];
    extra["exposure"] = 4.0;
    j["images"].push_back(extra);
  });
  auto s = wtex::load_session(dir_);
  EXPECT_TRUE(s.ok()) << s.error().message();
}

TEST_F(SessionGrid, AxisWithOneValueIsRefused) {
  write({2, 2});
  edit([](json& j) {
    j["axes"][1]["values"] = {0};
    for (auto& e : j["images"]) e["indices"][1] = 0;
  });
  expect_error(wtex::ErrorCode::InvalidData, "axes[1].values", "axis 'lamp' has 1 value(s); a sampling axis needs at least 2");
}

TEST_F(SessionGrid, TooManyAxesForTheTensorRank) {
  write({2, 2});
  edit([](json& j) {
    for (int a = 2; a < 7; ++a) {
      j["axes"].push_back({{"name", "extra_" + std::to_string(a)}, {"values", {0, 1}}, {"periodic", false}, {"unit", "index"}});
      for (auto& e : j["images"]) e["indices"].push_back(0);
    }
  });
  expect_error(wtex::ErrorCode::LimitExceeded, "axes", "7 sampling axes; image sessions have at most 6");
}

TEST_F(SessionGrid, GridBeyondThirtyTwoBitIndicesIsRefused) {
  write({2, 2});
  // 2 x 2 x 65536 x 65536 = 2^34 points: refused from the axes alone, before
  // the images (which cover only 4 of them) are looked at.
  edit([](json& j) {
    json big = json::array();
    for (int i = 0; i < 65536; ++i) big.push_back(i);
    for (const char* name : {"u", "v"}) {
      j["axes"].push_back({{"name", name}, {"values", big}, {"periodic", false}, {"unit", "index"}});
      for (auto& e : j["images"]) e["indices"].push_back(0);
    }
  });
  expect_error(wtex::ErrorCode::LimitExceeded, "axes", "axes[0..3] span more than 2^32 grid points");
}

TEST_F(SessionGrid, IndicesMustMatchTheRank) {
  write({2, 2, 2});
  edit([](json& j) { j["images"][3]["indices"] = {0, 1}; });
  expect_error(wtex::ErrorCode::InvalidData, "images[3].indices", "has 2 values for 3 axes");
}

TEST_F(SessionGrid, RoundTripKeepsEveryAxis) {
  const wtex::Session s = wtex_test::grid_session({2, 3, 2});
  auto back = wtex::session_from_json(wtex::session_to_json(s), "mem");
  ASSERT_TRUE(back.ok()) << back.error().message();
  ASSERT_EQ(back->axes.size(), 3u);
  for (size_t i = 0; i < s.images.size(); ++i) EXPECT_EQ(back->images[i].indices, s.images[i].indices);
  EXPECT_EQ(back->axes[2].name, "axis_2");
}

}  // namespace
