// What the accuracy-against-time sweep measures: one knob varied at a time
// around the default setting (wtex-encode's defaults: compact storage,
// ratio 20:1, db2, 3 levels, m = 16, eq. 13 lobe, 50 fit iterations; the
// runtime decodes every coefficient in float32; the input as simulated).
#pragma once

#include <string>
#include <vector>

namespace wtex::bench {

enum class Precision { Float32, Float16 };
const char* precision_name(Precision p);

struct Setting {
  std::string knob;   // "budget", "wavelet", ...: one CSV/table/plot per knob
  std::string label;  // human readable, e.g. "ratio 10:1"
  std::string value;  // the knob's value as in the CSV, e.g. "10"
  bool is_default = false;
  // Input: "" = the session given on the command line; otherwise the name of a
  // scene variant (scene_variants.h) simulated by the sweep.
  std::string input;
  std::vector<std::string> encode_args;  // wtex-encode flags besides SESSION and -o
  double decode_budget = 1.0;            // wtex-eval / wtex-view --budget
  Precision precision = Precision::Float32;
  // Excluded from the Pareto front and the "fastest setting" answer: it
  // changes the input, not a choice of the codec (the effects knob).
  bool changes_input = false;
  // Measurement order: round 0 (the default) first, then round 1 (one
  // informative value per knob), and so on, so a sweep cut short by
  // --time-limit still covers every knob. Tables keep the plan order.
  int round = 1;
};

struct PlanOptions {
  bool quick = false;          // one non-default value per knob, fewer ratios
  bool with_effects = true;    // the simulator-effects knob (needs a scene)
  std::vector<std::string> effect_variants;  // names from scene_variants.h, default first
};

// Default encode flags, spelled out so every row's command is explicit.
std::vector<std::string> default_encode_args();

std::vector<Setting> make_plan(const PlanOptions& options);

// Knob names in plan order, each once.
std::vector<std::string> knob_order(const std::vector<Setting>& plan);

}  // namespace wtex::bench
