// wtex-bench accuracy-time --quick on a tiny simulated session, end to end
// with the real programs: every output exists and the measurements are
// consistent with each other; a failing program stops the sweep with a
// message that names it.
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/program_runner.h"
#include "tests/support/sphere_scene.h"

namespace {

namespace fs = std::filesystem;
using wtex_test::program;
using wtex_test::run_program;

fs::path scratch() { return wtex_test::process_scratch("wtex_accuracy_time_test"); }

// A small Lambert + Torrance-Sparrow sphere on a 12-step turntable, with
// shadows and noise so the effects variants differ. A constant albedo keeps
// the coded parameters small enough for 20:1 at m = 16.
nlohmann::json tiny_scene() {
  wtex_test::SphereSceneSize z;
  z.pixels = 96;
  z.views = 12;
  z.step_deg = 30;
  z.rings = 8;
  z.segments = 16;
  nlohmann::json s = wtex_test::sphere_scene_json(z);
  s["material"]["albedo"]["pattern"] = "constant";
  s["effects"] = {{"shadows", true}, {"noise", {{"gain", 0.0002}, {"read_sigma", 0.001}}}};
  return s;
}

struct Tiny {
  fs::path scene, session;
};

const Tiny& tiny() {
  static Tiny t = [] {
    Tiny r{scratch() / "tiny.json", scratch() / "tiny-session"};
    std::ofstream(r.scene) << tiny_scene().dump(2);
    std::string log;
    if (run_program(program("wtex-simulate").string() + " " + r.scene.string() + " -o " + r.session.string() + " --quiet",
                    scratch(), &log) != 0)
      ADD_FAILURE() << log;
    return r;
  }();
  return t;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur += '"', ++i;
      else if (c == '"') quoted = false;
      else cur += c;
    } else if (c == '"') quoted = true;
    else if (c == ',') f.push_back(cur), cur.clear();
    else cur += c;
  }
  f.push_back(cur);
  return f;
}

std::vector<std::map<std::string, std::string>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  const auto header = split_csv_line(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto f = split_csv_line(line);
    EXPECT_EQ(f.size(), header.size()) << line;
    std::map<std::string, std::string> r;
    for (size_t i = 0; i < header.size() && i < f.size(); ++i) r[header[i]] = f[i];
    rows.push_back(r);
  }
  return rows;
}

double num(const std::map<std::string, std::string>& r, const std::string& k) {
  EXPECT_FALSE(r.at(k).empty()) << k << " of " << r.at("knob") << " " << r.at("setting");
  return r.at(k).empty() ? 0 : std::stod(r.at(k));
}

std::string bench_cmd(const fs::path& out, const std::string& extra = "") {
  setenv("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
  return program("wtex-bench").string() + " accuracy-time " + tiny().session.string() + " --out " + out.string() +
         " --scene " + tiny().scene.string() + " --quick --width 160 --height 120 --frames 3 --validation " + extra;
}

TEST(AccuracyTimeQuick, WritesEveryOutputAndConsistentFigures) {
  const fs::path out = scratch() / "quick";
  std::string log;
  ASSERT_EQ(run_program(bench_cmd(out, "--keep-going"), scratch(), &log), 0) << log;

  const std::vector<std::string> knobs = {"budget", "budget-prefix", "wavelet", "levels", "patch-size",
                                          "storage", "precision", "specular", "fit-iterations", "effects"};
  for (const auto& k : knobs)
    for (const char* ext : {".csv", ".md", ".png"}) {
      const fs::path f = out / (k + ext);
      ASSERT_TRUE(fs::exists(f)) << f;
      EXPECT_GT(fs::file_size(f), 50u) << f;
    }
  for (const char* f : {"all.csv", "pareto.csv", "pareto.md", "pareto.png", "report.md"})
    EXPECT_TRUE(fs::exists(out / f)) << f;

  const auto rows = read_csv(out / "all.csv");
  std::map<std::string, std::vector<std::map<std::string, std::string>>> by_knob;
  for (const auto& r : rows) by_knob[r.at("knob")].push_back(r);
  // Every setting must have worked except two that this tiny object cannot
  // reach (its coded parameters alone exceed the byte budget): paper storage
  // at 5:1 and m = 8 at 20:1 (raw bytes scale with m²). Those are recorded
  // as failed rows carrying the encoder's refusal (--keep-going).
  for (const auto& r : rows) {
    const bool may_refuse = (r.at("knob") == "storage" && r.at("value") == "paper") ||
                            (r.at("knob") == "patch-size" && r.at("value") == "8");
    if (!may_refuse) {
      EXPECT_EQ(r.at("status"), "ok") << r.at("knob") << " " << r.at("note");
    } else if (r.at("status") != "ok") {
      EXPECT_NE(r.at("note").find("wtex-encode exited with status 1: wtex-encode: InvalidArgument: impossible budget"),
                std::string::npos)
          << r.at("note");
    }
  }

  // Along the budget: more bytes, more PSNR (texel space, which the encoder optimises).
  auto& budget = by_knob["budget"];
  ASSERT_EQ(budget.size(), 3u);
  std::sort(budget.begin(), budget.end(), [](auto& a, auto& b) { return num(a, "bytes") < num(b, "bytes"); });
  for (size_t i = 1; i < budget.size(); ++i) {
    EXPECT_GT(num(budget[i], "psnr_texel_db"), num(budget[i - 1], "psnr_texel_db"));
    EXPECT_LT(num(budget[i], "ratio"), num(budget[i - 1], "ratio"));
  }
  for (const auto& r : rows) {
    if (r.at("status") != "ok") continue;
    EXPECT_GT(num(r, "bytes"), 0);
    EXPECT_GT(num(r, "encode_s"), 0);
    if (r.at("precision") == "float32") {
      EXPECT_GT(num(r, "decode_ms"), 0);
      // Exact, not a timing race: each frame's frame_ms is its decode_ms plus
      // a non-negative draw_ms, every frame of the orbit decodes (a new view
      // each), so the median frame is at least the median decode (order
      // statistics keep a per-frame >=), and CSV rounding keeps >=.
      // (frame = decode + draw does NOT hold between the medians.)
      EXPECT_GE(num(r, "frame_ms"), num(r, "decode_ms"));
    }
  }
  // A budget prefix decodes fewer coefficients: never better, same bytes.
  auto& prefix = by_knob["budget-prefix"];
  ASSERT_EQ(prefix.size(), 2u);
  EXPECT_EQ(prefix[0].at("decode_budget"), "1.000");
  EXPECT_LT(num(prefix[1], "psnr_texel_db"), num(prefix[0], "psnr_texel_db"));
  EXPECT_EQ(prefix[1].at("bytes"), prefix[0].at("bytes"));
  // float16 coefficients: same container; rounding to 11 significant bits
  // moves the PSNR by far less than 0.05 dB (a copy that lost any other
  // property of the container would move it by more).
  auto& precision = by_knob["precision"];
  ASSERT_EQ(precision.size(), 2u);
  EXPECT_EQ(precision[1].at("bytes"), precision[0].at("bytes"));
  EXPECT_NEAR(num(precision[1], "psnr_texel_db"), num(precision[0], "psnr_texel_db"), 0.05);
  // The default appears in several knobs and is measured once: identical figures.
  EXPECT_EQ(prefix[0].at("psnr_texel_db"), precision[0].at("psnr_texel_db"));
  EXPECT_EQ(prefix[0].at("frame_ms"), precision[0].at("frame_ms"));
  // Effects variants: each simulated, with its time.
  for (const auto& r : by_knob["effects"]) EXPECT_GT(num(r, "simulate_s"), 0) << r.at("setting");
  // Removing the noise cannot make the input harder to code.
  ASSERT_EQ(by_knob["effects"].size(), 2u);
  EXPECT_GT(num(by_knob["effects"][1], "psnr_texel_db"), num(by_knob["effects"][0], "psnr_texel_db"));

  // The Pareto front. Which settings make it depends on the measured frame
  // times (two settings of nearly equal PSNR swap places with timing noise),
  // so only what holds by construction is checked, on the figures as the CSV
  // prints them (frame_ms to 0.01 ms, PSNR to 0.001 dB; rounding keeps
  // ordering but not strictness: a slower row may be better by less than
  // 0.0005 dB and print equal):
  //  - every front row is a timed codec choice of all.csv, figures identical;
  //  - sorted by frame time, PSNR never decreasing along it;
  //  - complete: every timed codec choice of all.csv is matched or beaten
  //    in both time and PSNR by a front row (nothing non-dominated missing).
  const auto front = read_csv(out / "pareto.csv");
  ASSERT_FALSE(front.empty());
  auto timed_choice = [](const std::map<std::string, std::string>& r) {
    return r.at("status") == "ok" && r.at("input") == "session" && !r.at("frame_ms").empty();
  };
  const std::vector<std::string> figures = {"psnr_texel_db", "psnr_image_db", "bytes", "decode_ms", "frame_ms"};
  for (const auto& f : front) {
    const bool listed = std::any_of(rows.begin(), rows.end(), [&](const auto& r) {
      if (!timed_choice(r) || r.at("setting") != f.at("setting")) return false;
      return std::all_of(figures.begin(), figures.end(), [&](const std::string& k) { return r.at(k) == f.at(k); });
    });
    EXPECT_TRUE(listed) << f.at("setting") << " is on the front but not a timed codec choice of all.csv";
  }
  for (size_t i = 1; i < front.size(); ++i) {
    EXPECT_GE(num(front[i], "frame_ms"), num(front[i - 1], "frame_ms")) << front[i].at("setting");
    EXPECT_GE(num(front[i], "psnr_texel_db"), num(front[i - 1], "psnr_texel_db")) << front[i].at("setting");
  }
  size_t timed_choices = 0;
  for (const auto& r : rows) {
    if (!timed_choice(r)) continue;
    ++timed_choices;
    const bool covered = std::any_of(front.begin(), front.end(), [&](const auto& f) {
      return num(f, "frame_ms") <= num(r, "frame_ms") && num(f, "psnr_texel_db") >= num(r, "psnr_texel_db");
    });
    EXPECT_TRUE(covered) << r.at("knob") << " " << r.at("setting") << " is dominated by no front row";
  }
  EXPECT_LE(front.size(), timed_choices);
  std::ifstream rep(out / "report.md");
  const std::string report((std::istreambuf_iterator<char>(rep)), {});
  EXPECT_NE(report.find("What is the fastest setting that still gives 40.0 dB?"), std::string::npos);
  EXPECT_NE(report.find("What does another 1 dB cost"), std::string::npos);
  EXPECT_NE(report.find("(quick/pareto.png)"), std::string::npos) << "plots linked relative to the report's reader";
}

TEST(AccuracyTimeQuick, FailingProgramStopsTheSweepWithItsMessage) {
  // A bin folder whose wtex-encode always fails; the others are the real ones.
  const fs::path bin = scratch() / "broken-bin";
  fs::create_directories(bin);
  for (const char* p : {"wtex-simulate", "wtex-eval", "wtex-view"})
    fs::create_symlink(program(p), bin / p);
  {
    std::ofstream s(bin / "wtex-encode");
    s << "#!/bin/sh\necho 'wtex-encode: InvalidArgument: simulated failure' >&2\nexit 3\n";
  }
  fs::permissions(bin / "wtex-encode", fs::perms::owner_all);
  const fs::path out = scratch() / "broken";
  std::string log;
  const int rc = run_program(bench_cmd(out, "--bin-dir " + bin.string() + " --knobs budget"), scratch(), &log);
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("wtex-encode exited with status 3"), std::string::npos) << log;
  EXPECT_NE(log.find("simulated failure"), std::string::npos) << log;
  EXPECT_NE(log.find("command: "), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "report.md"));
  EXPECT_FALSE(fs::exists(out / "all.csv"));
}

TEST(AccuracyTimeQuick, BadInputIsRefusedClearly) {
  std::string log;
  const fs::path out = scratch() / "bad";
  EXPECT_EQ(run_program(program("wtex-bench").string() + " accuracy-time " + scratch().string() + "/nope --out " +
                            out.string(),
                        scratch(), &log),
            1);
  EXPECT_NE(log.find("not a capture session"), std::string::npos) << log;
  EXPECT_EQ(run_program(bench_cmd(out, "--knobs nonsense"), scratch(), &log), 1);
  EXPECT_NE(log.find("unknown knob 'nonsense'"), std::string::npos) << log;
  EXPECT_EQ(run_program(program("wtex-bench").string() + " accuracy-time " + tiny().session.string() + " --out " +
                            out.string() + " --knobs effects",
                        scratch(), &log),
            1);
  EXPECT_NE(log.find("needs --scene"), std::string::npos) << log;
}

}  // namespace
