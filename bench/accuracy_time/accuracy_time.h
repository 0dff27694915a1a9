// `wtex-bench accuracy-time`: the whole sweep, from a session to the folder
// of CSVs, Markdown tables, plots and the generated report (docs/accuracy-vs-time.md).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bench/accuracy_time/measure.h"
#include "common/core/result.h"

namespace wtex::bench {

struct AccuracyTimeOptions {
  MeasureOptions measure;            // programs, session, scene, work folder, view size...
  std::filesystem::path out;         // output folder (created)
  std::filesystem::path doc;         // optional: Markdown file whose generated section is replaced
  bool quick = false;
  bool keep_going = false;           // record a failed program in its row instead of stopping
  bool keep_work = false;
  double target_db = 40;
  double time_limit_min = 0;         // > 0: settings not started by then are listed as not run
  std::vector<std::string> knobs;    // empty: all
  std::filesystem::path python;      // runs the plot script
  std::filesystem::path plot_script;
};

struct AccuracyTimeSummary {
  size_t settings = 0, failed = 0, not_run = 0;
  double wall_seconds = 0;
  std::vector<std::string> written;  // output files
};

// Progress lines go to `progress`. Errors: bad options, a failed program
// (unless keep_going), an unwritable output, a failed plot.
Result<AccuracyTimeSummary> run_accuracy_time(AccuracyTimeOptions options,
                                              const std::function<void(const std::string&)>& progress);

// Replaces the text between "<!-- accuracy-time:begin -->" and
// "<!-- accuracy-time:end -->" in `doc` (both markers must be there).
Status splice_into_doc(const std::filesystem::path& doc, const std::string& generated);

// wtex-view's flags for a float16 coefficient decode, read from its --help
// ("--precision float16" or "--fp16"); empty when it has none.
std::vector<std::string> detect_view_float16_args(const std::filesystem::path& view_program,
                                                  const std::filesystem::path& work);

}  // namespace wtex::bench
