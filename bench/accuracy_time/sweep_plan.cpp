#include "bench/accuracy_time/sweep_plan.h"

#include <algorithm>
#include <cstdio>

namespace wtex::bench {

const char* precision_name(Precision p) { return p == Precision::Float16 ? "float16" : "float32"; }

namespace {

constexpr double kDefaultRatio = 20;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The default flags with `flag` set to `value` (added when not a default flag).
std::vector<std::string> with_flag(const std::string& flag, const std::string& value) {
  auto args = default_encode_args();
  auto it = std::find(args.begin(), args.end(), flag);
  if (it != args.end()) *(it + 1) = value;
  else args.insert(args.end(), {flag, value});
  return args;
}

Setting make(const std::string& knob, const std::string& label, const std::string& value, bool is_default,
             std::vector<std::string> args) {
  Setting s;
  s.knob = knob;
  s.label = label;
  s.value = value;
  s.is_default = is_default;
  s.encode_args = std::move(args);
  return s;
}

}  // namespace

std::vector<std::string> default_encode_args() {
  return {"--ratio",   number(kDefaultRatio), "--storage",    "compact", "--wavelet",        "db2",
          "--levels",  "3",                   "--patch-size", "16",      "--specular",       "torrance-sparrow",
          "--fit-iterations", "50"};
}

namespace {

// Round of a non-default value: its position in `by_importance` (+1), or
// one round after the last listed one.
int round_of(const std::string& value, const std::vector<std::string>& by_importance) {
  for (size_t i = 0; i < by_importance.size(); ++i)
    if (by_importance[i] == value) return int(i) + 1;
  return int(by_importance.size()) + 1;
}

// Rounds per knob (docs/accuracy-vs-time.md): the first value is the one
// that says most about the knob.
void assign_rounds(std::vector<Setting>& plan) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> importance = {
      {"budget", {"10", "5", "50", "200", "100", "14", "7", "30"}},
      {"budget-prefix", {"0.5", "0.25", "0.1", "0.75"}},
      {"wavelet", {"db1", "db4"}},
      {"levels", {"2", "4", "1"}},
      {"patch-size", {"8", "32"}},
      {"storage", {"paper", "compact"}},
      {"precision", {"float16"}},
      {"specular", {"torrance-sparrow-full", "none"}},
      {"fit-iterations", {"5", "0", "20", "2"}},
      {"effects", {"scene effects", "no effects", "shadows only", "noise only", "scene + interreflection"}},
  };
  for (auto& s : plan) {
    if (s.is_default && s.knob != "effects") {
      s.round = 0;
      continue;
    }
    for (const auto& [knob, order] : importance)
      if (knob == s.knob) s.round = round_of(s.value, order);
    // The effects default costs a simulation; it and the first variant form round 1.
    if (s.knob == "effects") s.round = std::max(1, s.round - 1);
    if (s.knob == "storage") s.round = 1;  // compact at 5:1 is budget 5:1, measured once
  }
}

}  // namespace

std::vector<Setting> make_plan(const PlanOptions& o) {
  std::vector<Setting> plan;
  // Coefficient budget: the container size the encoder aims at.
  const std::vector<double> ratios =
      o.quick ? std::vector<double>{5, 10, 20} : std::vector<double>{5, 7, 10, 14, 20, 30, 50, 100, 200};
  for (double r : ratios)
    plan.push_back(make("budget", "ratio " + number(r) + ":1", number(r), r == kDefaultRatio,
                        with_flag("--ratio", number(r))));
  // The runtime's budget prefix: the leading share of every block decoded.
  const std::vector<double> prefixes = o.quick ? std::vector<double>{1, 0.5} : std::vector<double>{1, 0.75, 0.5, 0.25, 0.1};
  for (double f : prefixes) {
    auto s = make("budget-prefix", "--budget " + number(f), number(f), f == 1, default_encode_args());
    s.decode_budget = f;
    plan.push_back(s);
  }
  const std::vector<std::string> wavelets = o.quick ? std::vector<std::string>{"db1", "db2"}
                                                    : std::vector<std::string>{"db1", "db2", "db4"};
  for (const auto& w : wavelets) plan.push_back(make("wavelet", w, w, w == "db2", with_flag("--wavelet", w)));
  const std::vector<int> levels = o.quick ? std::vector<int>{2, 3} : std::vector<int>{1, 2, 3, 4};
  for (int l : levels)
    plan.push_back(make("levels", std::to_string(l) + " levels", std::to_string(l), l == 3,
                        with_flag("--levels", std::to_string(l))));
  const std::vector<int> patches = o.quick ? std::vector<int>{8, 16} : std::vector<int>{8, 16, 32};
  for (int m : patches)
    plan.push_back(make("patch-size", "m = " + std::to_string(m), std::to_string(m), m == 16,
                        with_flag("--patch-size", std::to_string(m))));
  // Paper storage cannot reach 20:1 on a real object (its 1-byte albedo alone
  // is about a sixth of the raw input), so both modes are compared at 5:1.
  for (const std::string st : {"compact", "paper"}) {
    auto args = with_flag("--storage", st);
    *(std::find(args.begin(), args.end(), "--ratio") + 1) = "5";
    plan.push_back(make("storage", st + " at 5:1", st, false, args));
  }
  for (Precision p : {Precision::Float32, Precision::Float16}) {
    auto s = make("precision", std::string("coefficients in ") + precision_name(p), precision_name(p),
                  p == Precision::Float32, default_encode_args());
    s.precision = p;
    plan.push_back(s);
  }
  const std::vector<std::string> lobes = o.quick ? std::vector<std::string>{"torrance-sparrow", "torrance-sparrow-full"}
                                                 : std::vector<std::string>{"none", "torrance-sparrow", "torrance-sparrow-full"};
  for (const auto& l : lobes) {
    const std::string label = l == "none" ? "no lobe" : l == "torrance-sparrow" ? "eq. 13 (simplified)" : "eq. 9 (full)";
    plan.push_back(make("specular", label, l, l == "torrance-sparrow", with_flag("--specular", l)));
  }
  const std::vector<int> iterations = o.quick ? std::vector<int>{5, 50} : std::vector<int>{0, 2, 5, 20, 50};
  for (int it : iterations)
    plan.push_back(make("fit-iterations", std::to_string(it) + " LM iterations", std::to_string(it), it == 50,
                        with_flag("--fit-iterations", std::to_string(it))));
  if (o.with_effects) {
    for (size_t i = 0; i < o.effect_variants.size(); ++i) {
      auto s = make("effects", o.effect_variants[i], o.effect_variants[i], i == 0, default_encode_args());
      s.input = o.effect_variants[i];
      s.changes_input = true;
      plan.push_back(s);
    }
  }
  assign_rounds(plan);
  return plan;
}

std::vector<std::string> knob_order(const std::vector<Setting>& plan) {
  std::vector<std::string> knobs;
  for (const auto& s : plan)
    if (std::find(knobs.begin(), knobs.end(), s.knob) == knobs.end()) knobs.push_back(s.knob);
  return knobs;
}

}  // namespace wtex::bench
