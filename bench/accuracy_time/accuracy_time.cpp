#include "bench/accuracy_time/accuracy_time.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <algorithm>
#include <map>
#include <thread>

#include "bench/accuracy_time/report.h"
#include "bench/accuracy_time/scene_variants.h"
#include "bench/accuracy_time/subprocess.h"
#include "bench/accuracy_time/sweep_plan.h"
#include "common/core/atomic_file.h"

namespace wtex::bench {

namespace fs = std::filesystem;

namespace {

const char* kBegin = "<!-- accuracy-time:begin -->";
const char* kEnd = "<!-- accuracy-time:end -->";

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  if (!(in >> a >> b >> c)) return "unknown";
  return fixed(a, 2) + " / " + fixed(b, 2) + " / " + fixed(c, 2);
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

std::string knob_description(const std::string& knob) {
  static const std::map<std::string, std::string> d = {
      {"budget", "the coefficient budget: `wtex-encode --ratio R` (container bytes = raw / R)"},
      {"budget-prefix", "the runtime's budget prefix: `wtex-eval/wtex-view --budget F` decode the leading share F of "
                        "every block of the default container"},
      {"wavelet", "the wavelet: `wtex-encode --wavelet`"},
      {"levels", "decomposition levels per axis: `wtex-encode --levels` (capped by what each axis allows)"},
      {"patch-size", "the patch size m: `wtex-encode --patch-size`"},
      {"storage", "the storage mode: `wtex-encode --storage`, both at `--ratio 5` (paper storage cannot reach 20:1: "
                  "its 1-byte albedo alone is about a sixth of the raw input)"},
      {"precision", "the coefficient precision at decode (float32 against float16)"},
      {"specular", "the specular model of the fit: `wtex-encode --specular`"},
      {"fit-iterations", "Levenberg–Marquardt iterations of the lobe fit: `wtex-encode --fit-iterations`"},
      {"effects", "the simulator's effects on the input: the scene re-simulated with effects switched off or on, "
                  "each encoded with the default settings; PSNR is against that variant's own input"}};
  auto it = d.find(knob);
  return it == d.end() ? knob : it->second;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const auto& x : v) {
    if (!s.empty()) s += sep;
    s += x;
  }
  return s;
}

}  // namespace

Status splice_into_doc(const fs::path& doc, const std::string& generated) {
  auto text = read_file(doc, 16u << 20);
  if (!text) return text.error();
  const auto a = text->find(kBegin), b = text->find(kEnd);
  if (a == std::string::npos || b == std::string::npos || b < a)
    return make_error(ErrorCode::InvalidData, doc.string() + ": needs the markers " + kBegin + " and " + kEnd +
                                                  " (in this order) around the generated section");
  const std::string out = text->substr(0, a + std::string(kBegin).size()) + "\n" + generated + text->substr(b);
  return write_file_atomic(doc, out);
}

std::vector<std::string> detect_view_float16_args(const fs::path& view_program, const fs::path& work) {
  auto run = run_program({view_program, {"--help"}, work / "wtex-view-help"});
  if (!run) return {};
  std::ifstream in(run->stdout_log);
  const std::string help((std::istreambuf_iterator<char>(in)), {});
  // wtex-view --precision fp32|fp16 (runtime/residual_decoder.h): the real GPU float16 decode.
  if (help.find("--precision") != std::string::npos && help.find("fp16") != std::string::npos)
    return {"--precision", "fp16"};
  return {};
}

Result<AccuracyTimeSummary> run_accuracy_time(AccuracyTimeOptions o,
                                              const std::function<void(const std::string&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  MeasureOptions& m = o.measure;
  if (!fs::is_regular_file(m.session / "session.json"))
    return make_error(ErrorCode::NotFound, m.session.string() + ": not a capture session (no session.json)");
  if (!m.scene.empty() && !fs::is_regular_file(m.scene))
    return make_error(ErrorCode::NotFound, m.scene.string() + ": scene file not found");
  for (const auto& p : {m.programs.simulate, m.programs.encode, m.programs.eval, m.programs.view})
    if (::access(p.c_str(), X_OK) != 0)
      return make_error(ErrorCode::NotFound, p.string() + ": program not found (build it, or pass --bin-dir)");
  if (!o.doc.empty() && !fs::is_regular_file(o.doc))
    return make_error(ErrorCode::NotFound, o.doc.string() + ": --doc file not found");
  // The plan before any folder is made: a bad --knobs leaves nothing behind.
  PlanOptions po;
  po.quick = o.quick;
  po.with_effects = !m.scene.empty();
  po.effect_variants = effect_variant_names(o.quick);
  std::vector<Setting> plan;
  for (const auto& s : make_plan(po))
    if (o.knobs.empty() || std::find(o.knobs.begin(), o.knobs.end(), s.knob) != o.knobs.end()) plan.push_back(s);
  for (const auto& k : o.knobs) {
    bool known = false;
    for (const auto& s : make_plan({o.quick, true, effect_variant_names(o.quick)})) known = known || s.knob == k;
    if (!known) return make_error(ErrorCode::InvalidArgument, "--knobs: unknown knob '" + k + "'");
    if (k == "effects" && m.scene.empty())
      return make_error(ErrorCode::InvalidArgument, "--knobs effects needs --scene SCENE.json");
  }
  if (plan.empty()) return make_error(ErrorCode::InvalidArgument, "nothing to measure");
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) return make_error(ErrorCode::Io, o.out.string() + ": cannot create the output folder: " + ec.message());
  const bool own_work = m.work.empty();
  if (own_work) m.work = fs::temp_directory_path() / ("wtex-bench-" + std::to_string(::getpid()));
  fs::create_directories(m.work, ec);
  if (ec) return make_error(ErrorCode::Io, m.work.string() + ": cannot create the work folder: " + ec.message());
  struct WorkCleanup {
    fs::path dir;
    bool keep;
    ~WorkCleanup() {
      std::error_code e;
      if (!keep) fs::remove_all(dir, e);
    }
  } cleanup{m.work, o.keep_work || !own_work};

  m.view_float16_args = detect_view_float16_args(m.programs.view, m.work);
  progress(m.view_float16_args.empty()
               ? "wtex-view has no float16 decode option: float16 is emulated on the CPU and not timed"
               : "wtex-view decodes float16 with: " + join(m.view_float16_args, " "));

  if (m.scene.empty()) progress("no --scene: the effects knob is skipped");

  const std::string load_start = load_average();
  Measurer measurer(m);
  measurer.log = progress;
  std::vector<Row> rows(plan.size());
  AccuracyTimeSummary summary;
  // Measured round by round (sweep_plan.h), stored in plan order.
  std::vector<size_t> order(plan.size());
  for (size_t i = 0; i < plan.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return plan[a].round < plan[b].round; });
  for (size_t n = 0; n < order.size(); ++n) {
    const Setting& s = plan[order[n]];
    Row& row = rows[order[n]];
    const double elapsed_min = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 60;
    if (o.time_limit_min > 0 && elapsed_min > o.time_limit_min) {
      row.setting = s;
      row.not_run = true;
      row.failure = "not run: --time-limit " + fixed(o.time_limit_min, 0) + " min reached";
      ++summary.not_run;
      continue;
    }
    progress("[" + std::to_string(n + 1) + "/" + std::to_string(plan.size()) + "] " + s.knob + ": " + s.label +
             (s.is_default ? " (default)" : "") + "  (" + fixed(elapsed_min, 1) + " min)");
    auto r = measurer.measure(s);
    if (!s.input.empty()) measurer.drop_variant(s.input);
    if (!r) {
      if (!o.keep_going)
        return make_error(r.error().code(), s.knob + " '" + s.label + "': " + r.error().detail() +
                                                "\n(--keep-going records failures and goes on)");
      progress("  FAILED: " + r.error().message());
      row.setting = s;
      row.failure = r.error().detail();
      ++summary.failed;
      continue;
    }
    row = r.value();
  }
  summary.settings = rows.size();

  // Outputs: one CSV and table per knob, all rows, the front, the answers.
  auto write = [&](const fs::path& p, const std::string& text) -> Status {
    auto st = write_file_atomic(p, text);
    if (st) summary.written.push_back(p.string());
    return st;
  };
  const auto knobs = knob_order(plan);
  for (const auto& k : knobs) {
    std::vector<Row> kr;
    for (const auto& r : rows)
      if (r.setting.knob == k) kr.push_back(r);
    WTEX_TRY(write(o.out / (k + ".csv"), rows_csv(kr)));
    WTEX_TRY(write(o.out / (k + ".md"), knob_table_markdown(rows, k)));
  }
  WTEX_TRY(write(o.out / "all.csv", rows_csv(rows)));
  const auto front = pareto_front(rows);
  WTEX_TRY(write(o.out / "pareto.csv", rows_csv(front)));
  WTEX_TRY(write(o.out / "pareto.md", pareto_markdown(front)));
  const Answers answers = answer_questions(rows, o.target_db);

  // Plots (matplotlib): <knob>.png and pareto.png.
  {
    std::vector<std::string> args = {o.plot_script.string(), (o.out / "all.csv").string(),
                                     (o.out / "pareto.csv").string(), o.out.string()};
    auto run = run_program({o.python, args, m.work / "plot"});
    if (!run) return make_error(run.error().code(), "plotting failed: " + run.error().detail());
    for (const auto& k : knobs) summary.written.push_back((o.out / (k + ".png")).string());
    summary.written.push_back((o.out / "pareto.png").string());
  }
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // The generated report, linking the plots relative to where it is read.
  const fs::path base = o.doc.empty() ? o.out.parent_path() : o.doc.parent_path();
  const std::string rel = fs::absolute(o.out).lexically_normal().lexically_relative(fs::absolute(base).lexically_normal()).string();
  std::string device;
  for (const auto& r : rows)
    if (!r.device.empty()) device = r.device;
  std::string md = "<!-- Generated by `wtex-bench accuracy-time`; edits here are overwritten. -->\n\n";
  md += "Measured " + utc_now() + (o.quick ? " (**--quick**: reduced knob values)" : "") + " on " +
        std::to_string(std::thread::hardware_concurrency()) + " CPU cores; Vulkan device: " +
        (device.empty() ? std::string("none reported") : device) + ". Load average (1/5/15 min) " + load_start +
        " at the start and " + load_average() + " at the end; the sweep took " + fixed(summary.wall_seconds / 60, 1) +
        " min for " + std::to_string(rows.size()) + " settings (" + std::to_string(summary.failed) + " failed, " +
        std::to_string(summary.not_run) + " not run for lack of time). "
        "Runtime figures are medians over " + std::to_string(m.view_frames) + " new views at " +
        std::to_string(m.view_width) + "×" + std::to_string(m.view_height) + " (`wtex-view --frames " +
        std::to_string(m.view_frames) + " --azimuth " + fixed(m.view_start_azimuth, 1) +
        "`: every frame is a view between captured samples, so each one decodes).\n\n";
  md += "Default setting: `wtex-encode " + join(default_encode_args(), " ") +
        "`, decoded with `--budget 1` in float32, on the session as given.\n\n";
  md += "## Answers (from the measurements)\n\n" + answers.markdown;
  md += "## Pareto front across all knobs\n\nSettings no other setting beats on both frame time and texel PSNR.\n\n";
  md += "![Texel PSNR against frame ms, every setting, Pareto front](" + rel + "/pareto.png)\n\n" + pareto_markdown(front) + "\n";
  md += "## Knobs, one at a time\n\n";
  for (const auto& k : knobs) {
    md += "### " + k + "\n\nVaried: " + knob_description(k) + ". Data: [`" + k + ".csv`](" + rel + "/" + k + ".csv).\n\n";
    md += "![" + k + ": PSNR against time](" + rel + "/" + k + ".png)\n\n" + knob_table_markdown(rows, k) + "\n";
  }
  WTEX_TRY(write(o.out / "report.md", md));
  if (!o.doc.empty()) {
    WTEX_TRY(splice_into_doc(o.doc, md));
    summary.written.push_back(o.doc.string());
  }
  return summary;
}

}  // namespace wtex::bench
