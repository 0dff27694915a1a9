// The arithmetic behind the generated answers: interpolation, the Pareto
// front and the "fastest setting at D dB" choice, on rows made by hand.
#include <gtest/gtest.h>

#include "bench/accuracy_time/report.h"

namespace {
using wtex::bench::Row;

Row row(const std::string& knob, const std::string& value, double psnr, double frame_ms, uint64_t bytes,
        bool is_default = false) {
  Row r;
  r.setting.knob = knob;
  r.setting.label = knob + " " + value;
  r.setting.value = value;
  r.setting.is_default = is_default;
  r.setting.encode_args = {"--" + knob, value};
  r.ok = true;
  r.psnr_texel_db = psnr;
  r.psnr_image_db = psnr - 1;
  r.frame_ms = frame_ms;
  r.decode_ms = frame_ms / 2;
  r.bytes = bytes;
  r.ratio = 1e6 / double(bytes);
  r.encode_s = 1;
  return r;
}

TEST(AccuracyTimeReport, InterpolatesInsideAndRefusesOutside) {
  const std::vector<double> x = {30, 35, 40}, y = {1, 2, 4};
  EXPECT_DOUBLE_EQ(*wtex::bench::interpolate(x, y, 37.5), 3.0);
  EXPECT_DOUBLE_EQ(*wtex::bench::interpolate(x, y, 30), 1.0);
  EXPECT_FALSE(wtex::bench::interpolate(x, y, 41).has_value());
  EXPECT_FALSE(wtex::bench::interpolate({30}, {1}, 30).has_value());
  // Equal abscissae: no division by zero.
  EXPECT_DOUBLE_EQ(*wtex::bench::interpolate({30, 30, 31}, {1, 5, 7}, 30), 1.0);
}

TEST(AccuracyTimeReport, ParetoFrontDropsDominatedAndDuplicateRows) {
  std::vector<Row> rows = {row("budget", "10", 40, 100, 2000), row("budget", "20", 36, 60, 1000, true),
                           row("wavelet", "db4", 35, 80, 1000),  // dominated by budget 20
                           row("budget", "5", 43, 150, 4000)};
  Row dup = rows[1];  // the default again, under another knob
  dup.setting.knob = "levels";
  rows.push_back(dup);
  Row input = row("effects", "no effects", 50, 10, 1000);
  input.setting.changes_input = true;  // not a codec choice
  rows.push_back(input);
  const auto front = wtex::bench::pareto_front(rows);
  ASSERT_EQ(front.size(), 3u);
  EXPECT_EQ(front[0].setting.value, "20");
  EXPECT_EQ(front[1].setting.value, "10");
  EXPECT_EQ(front[2].setting.value, "5");
  for (size_t i = 1; i < front.size(); ++i) {
    EXPECT_GT(*front[i].frame_ms, *front[i - 1].frame_ms);
    EXPECT_GT(*front[i].psnr_texel_db, *front[i - 1].psnr_texel_db);
  }
}

TEST(AccuracyTimeReport, FastestAtTargetAndCostOfOneDb) {
  std::vector<Row> rows = {row("budget", "5", 43, 150, 4000), row("budget", "10", 40.5, 100, 2000),
                           row("budget", "20", 36, 60, 1000, true), row("wavelet", "db1", 41, 90, 2500)};
  Row input = row("effects", "no effects", 50, 10, 1000);
  input.setting.changes_input = true;
  rows.push_back(input);
  const auto a = wtex::bench::answer_questions(rows, 40);
  ASSERT_TRUE(a.fastest_at_target.has_value());
  EXPECT_EQ(a.fastest_at_target->setting.label, "wavelet db1");
  // 40 -> 41 dB along the budget lies between 10:1 (40.5) and 5:1 (43).
  EXPECT_NE(a.markdown.find("| 40.00 dB | 41.00 dB |"), std::string::npos) << a.markdown;
  EXPECT_NE(a.markdown.find("| 36.00 dB | 37.00 dB |"), std::string::npos) << a.markdown;

  const auto none = wtex::bench::answer_questions(rows, 60);
  EXPECT_FALSE(none.fastest_at_target.has_value());
  EXPECT_NE(none.markdown.find("No measured setting reaches 60.0 dB"), std::string::npos);
}

TEST(AccuracyTimeReport, FailedRowsAreTabulatedNotDropped) {
  Row failed;
  failed.setting.knob = "storage";
  failed.setting.label = "paper at 5:1";
  failed.failure = "wtex-encode exited with status 1\n  command: ...";
  std::vector<Row> rows = {row("storage", "compact", 40, 100, 2000), failed};
  const std::string md = wtex::bench::knob_table_markdown(rows, "storage");
  EXPECT_NE(md.find("failed: wtex-encode exited with status 1"), std::string::npos) << md;
  const std::string csv = wtex::bench::rows_csv(rows);
  EXPECT_NE(csv.find(",failed,"), std::string::npos) << csv;
}

}  // namespace
