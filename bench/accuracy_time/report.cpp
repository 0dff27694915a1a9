#include "bench/accuracy_time/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "bench/accuracy_time/sweep_plan.h"

namespace wtex::bench {

namespace {

std::string num(std::optional<double> v, int digits) {
  if (!v) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, *v);
  return buf;
}

std::string grouped(uint64_t v) {
  std::string s = std::to_string(v), out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (i > 0 && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

std::string bytes_text(std::optional<uint64_t> b) { return b ? grouped(*b) : ""; }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string md_cell(std::string s) {
  for (auto& c : s)
    if (c == '\n') c = ' ';
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

std::string join_args(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) {
    if (!s.empty()) s += ' ';
    s += x;
  }
  return s;
}

// "knob: label" for a row, "(default)" added for the default setting.
std::string setting_name(const Row& r) {
  return r.setting.knob + ": " + r.setting.label + (r.setting.is_default ? " (default)" : "");
}

bool is_codec_choice(const Row& r) { return r.ok && !r.setting.changes_input && r.psnr_texel_db; }

std::string row_summary(const Row& r) {
  return "**" + setting_name(r) + "**: " + num(r.psnr_texel_db, 2) + " dB texel / " + num(r.psnr_image_db, 2) +
         " dB image, " + bytes_text(r.bytes) + " bytes (" + num(r.ratio, 1) + ":1), encode " + num(r.encode_s, 1) +
         " s, GPU decode " + (r.decode_ms ? num(r.decode_ms, 1) + " ms" : std::string("not timed")) + " per new view, frame " +
         (r.frame_ms ? num(r.frame_ms, 1) + " ms" : std::string("not timed"));
}

}  // namespace

std::string measurement_key(const Setting& s) {
  return s.input + "|" + join_args(s.encode_args) + "|" + std::to_string(s.decode_budget) + "|" +
         precision_name(s.precision);
}

std::string rows_csv(const std::vector<Row>& rows) {
  std::string out =
      "knob,setting,value,default,input,encode_args,decode_budget,precision,status,psnr_texel_db,psnr_image_db,"
      "albedo_psnr_db,bytes,ratio,coefficients_kept,encode_s,decode_ms,draw_ms,frame_ms,table_ms,simulate_s,"
      "simulate_split,device,note\n";
  for (const auto& r : rows) {
    const Setting& s = r.setting;
    std::vector<std::string> f = {s.knob,
                                  s.label,
                                  s.value,
                                  s.is_default ? "1" : "0",
                                  s.input.empty() ? "session" : s.input,
                                  join_args(s.encode_args),
                                  num(s.decode_budget, 3),
                                  precision_name(s.precision),
                                  r.ok ? "ok" : r.not_run ? "not-run" : "failed",
                                  num(r.psnr_texel_db, 3),
                                  num(r.psnr_image_db, 3),
                                  num(r.albedo_psnr_db, 3),
                                  r.bytes ? std::to_string(*r.bytes) : "",
                                  num(r.ratio, 3),
                                  r.coefficients_kept ? std::to_string(*r.coefficients_kept) : "",
                                  num(r.encode_s, 3),
                                  num(r.decode_ms, 2),
                                  num(r.draw_ms, 2),
                                  num(r.frame_ms, 2),
                                  num(r.table_ms, 2),
                                  num(r.simulate_s, 3),
                                  r.simulate_split,
                                  r.device,
                                  r.ok ? r.note : first_line(r.failure)};
    for (size_t i = 0; i < f.size(); ++i) {
      if (i) out += ',';
      out += csv_field(f[i]);
    }
    out += "\n";
  }
  return out;
}

std::string knob_table_markdown(const std::vector<Row>& rows, const std::string& knob) {
  bool effects = false;
  for (const auto& r : rows)
    if (r.setting.knob == knob && r.simulate_s) effects = true;
  std::string md = "| setting | texel PSNR (dB) | image PSNR (dB) |";
  md += effects ? " albedo PSNR (dB) | simulate (s) | effect stages |" : "";
  md += " bytes | ratio | encode (s) | GPU decode / new view (ms) | frame (ms) | note |\n|---|---|---|";
  md += effects ? "---|---|---|" : "";
  md += "---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    if (r.setting.knob != knob) continue;
    md += "| " + md_cell(r.setting.label + (r.setting.is_default ? " (default)" : "")) + " | ";
    if (!r.ok) {
      md += " | |";
      if (effects) md += " | | |";
      md += " | | | | | " + std::string(r.not_run ? "" : "failed: ") + md_cell(first_line(r.failure)) + " |\n";
      continue;
    }
    md += num(r.psnr_texel_db, 2) + " | " + num(r.psnr_image_db, 2) + " |";
    if (effects) md += " " + num(r.albedo_psnr_db, 2) + " | " + num(r.simulate_s, 2) + " | " + md_cell(r.simulate_split) + " |";
    md += " " + bytes_text(r.bytes) + " | " + num(r.ratio, 1) + ":1 | " + num(r.encode_s, 1) + " | " + num(r.decode_ms, 1) +
          " | " + num(r.frame_ms, 1) + " | " + md_cell(r.note) + " |\n";
  }
  return md;
}

std::vector<Row> pareto_front(const std::vector<Row>& rows) {
  std::vector<Row> cand;
  std::set<std::string> seen;
  // One row per measurement; the default's own name wins when it appears in several knobs.
  std::vector<const Row*> order;
  for (const auto& r : rows)
    if (is_codec_choice(r) && r.frame_ms) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(),
                   [](const Row* a, const Row* b) { return a->setting.is_default > b->setting.is_default; });
  for (const Row* r : order)
    if (seen.insert(measurement_key(r->setting)).second) cand.push_back(*r);
  std::sort(cand.begin(), cand.end(), [](const Row& a, const Row& b) {
    if (*a.frame_ms != *b.frame_ms) return *a.frame_ms < *b.frame_ms;
    return *a.psnr_texel_db > *b.psnr_texel_db;
  });
  std::vector<Row> front;
  for (const auto& r : cand)
    if (front.empty() || *r.psnr_texel_db > *front.back().psnr_texel_db) front.push_back(r);
  return front;
}

std::string pareto_markdown(const std::vector<Row>& front) {
  std::string md =
      "| setting | texel PSNR (dB) | image PSNR (dB) | bytes | frame (ms) | GPU decode (ms) | encode (s) | ms per extra dB "
      "(from the previous row) |\n|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < front.size(); ++i) {
    const Row& r = front[i];
    std::string slope;
    if (i > 0) {
      const double db = *r.psnr_texel_db - *front[i - 1].psnr_texel_db;  // > 0 on a front
      if (db > 0) slope = num((*r.frame_ms - *front[i - 1].frame_ms) / db, 1);
    }
    md += "| " + md_cell(setting_name(r)) + " | " + num(r.psnr_texel_db, 2) + " | " + num(r.psnr_image_db, 2) + " | " +
          bytes_text(r.bytes) + " | " + num(r.frame_ms, 1) + " | " + num(r.decode_ms, 1) + " | " + num(r.encode_s, 1) +
          " | " + slope + " |\n";
  }
  return md;
}

std::optional<double> interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.size() < 2 || x.size() != y.size() || at < x.front() || at > x.back()) return std::nullopt;
  for (size_t i = 1; i < x.size(); ++i) {
    if (at > x[i]) continue;
    const double span = x[i] - x[i - 1];
    // Equal x (two settings with the same PSNR): take the first; no division by 0.
    if (span <= 0) return y[i - 1];
    const double t = (at - x[i - 1]) / span;
    return y[i - 1] + t * (y[i] - y[i - 1]);
  }
  return y.back();
}

Answers answer_questions(const std::vector<Row>& rows, double target_db) {
  Answers a;
  std::string& md = a.markdown;
  const std::string target = num(target_db, 1) + " dB";

  // 1. The fastest setting that reaches the target.
  std::vector<const Row*> reach;
  std::set<std::string> seen;
  for (const auto& r : rows)
    if (is_codec_choice(r) && *r.psnr_texel_db >= target_db && seen.insert(measurement_key(r.setting)).second)
      reach.push_back(&r);
  md += "### What is the fastest setting that still gives " + target + "?\n\n";
  md += "Texel-space PSNR (the encoder's measure) at or above " + target +
        ", among the codec choices (the effects knob changes the input, not the codec, and is left out).\n\n";
  if (reach.empty()) {
    const Row* best = nullptr;
    for (const auto& r : rows)
      if (is_codec_choice(r) && (!best || *r.psnr_texel_db > *best->psnr_texel_db)) best = &r;
    md += "No measured setting reaches " + target + ". ";
    md += best ? "The highest is " + row_summary(*best) + ".\n\n" : std::string("No setting was measured.\n\n");
  } else {
    std::vector<const Row*> timed;
    for (const Row* r : reach)
      if (r->frame_ms) timed.push_back(r);
    std::sort(timed.begin(), timed.end(), [](const Row* x, const Row* y) { return *x->frame_ms < *y->frame_ms; });
    if (!timed.empty()) {
      a.fastest_at_target = *timed.front();
      md += "- Fastest to draw (frame ms at the runtime): " + row_summary(*timed.front()) + ".\n";
    }
    const Row* enc = nullptr;
    for (const Row* r : reach)
      if (r->encode_s && (!enc || *r->encode_s < *enc->encode_s)) enc = r;
    if (enc) md += "- Fastest to encode: " + row_summary(*enc) + ".\n";
    const Row* small = nullptr;
    for (const Row* r : reach)
      if (r->bytes && (!small || *r->bytes < *small->bytes)) small = r;
    if (small) md += "- Smallest: " + row_summary(*small) + ".\n";
    md += "\nEvery setting that reaches " + target + ", by frame time:\n\n";
    md += "| setting | texel PSNR (dB) | frame (ms) | GPU decode (ms) | bytes | encode (s) |\n|---|---|---|---|---|---|\n";
    for (const Row* r : timed)
      md += "| " + md_cell(setting_name(*r)) + " | " + num(r->psnr_texel_db, 2) + " | " + num(r->frame_ms, 1) + " | " +
            num(r->decode_ms, 1) + " | " + bytes_text(r->bytes) + " | " + num(r->encode_s, 1) + " |\n";
    for (const Row* r : reach)
      if (!r->frame_ms)
        md += "| " + md_cell(setting_name(*r)) + " | " + num(r->psnr_texel_db, 2) + " | not timed | not timed | " +
              bytes_text(r->bytes) + " | " + num(r->encode_s, 1) + " |\n";
    md += "\n";
  }

  // 2. The cost of one more dB along the coefficient budget.
  std::vector<const Row*> budget;
  const Row* def = nullptr;
  for (const auto& r : rows) {
    if (r.setting.knob != "budget" || !is_codec_choice(r) || !r.bytes) continue;
    budget.push_back(&r);
    if (r.setting.is_default) def = &r;
  }
  std::sort(budget.begin(), budget.end(),
            [](const Row* x, const Row* y) { return *x->psnr_texel_db < *y->psnr_texel_db; });
  md += "### What does another 1 dB cost in bytes and in milliseconds?\n\n";
  md += "Along the coefficient budget (the knob that trades size for accuracy), interpolated piecewise linearly "
        "between the measured ratios (bytes on a log scale):\n\n";
  std::vector<double> p, lb, fm, dm, es;
  bool timed_all = true;
  for (const Row* r : budget) {
    p.push_back(*r->psnr_texel_db);
    lb.push_back(std::log(double(*r->bytes)));  // bytes > 0 for any written container
    es.push_back(r->encode_s.value_or(0));
    timed_all = timed_all && r->frame_ms && r->decode_ms;
    fm.push_back(r->frame_ms.value_or(0));
    dm.push_back(r->decode_ms.value_or(0));
  }
  std::vector<double> from;
  if (def) from.push_back(*def->psnr_texel_db);
  from.push_back(target_db);
  md += "| from | to | bytes | extra bytes | frame (ms) | extra frame ms | GPU decode (ms) | extra decode ms | encode (s) | "
        "extra encode s |\n|---|---|---|---|---|---|---|---|---|---|\n";
  int answered = 0;
  for (double f : from) {
    const auto b0 = interpolate(p, lb, f), b1 = interpolate(p, lb, f + 1);
    if (!b0 || !b1) {
      md += "| " + num(f, 2) + " dB | " + num(f + 1, 2) + " dB | outside the measured range (" +
            (p.empty() ? std::string("no budget rows") : num(p.front(), 2) + "–" + num(p.back(), 2) + " dB") +
            ") | | | | | | | |\n";
      continue;
    }
    ++answered;
    const double B0 = std::exp(*b0), B1 = std::exp(*b1);
    md += "| " + num(f, 2) + " dB | " + num(f + 1, 2) + " dB | " + grouped(uint64_t(std::llround(B0))) + " → " +
          grouped(uint64_t(std::llround(B1))) + " | +" + grouped(uint64_t(std::llround(std::max(0.0, B1 - B0)))) + " (" +
          num(100 * (B1 / B0 - 1), 0) + " %) | ";  // B0 > 0: exp of a finite log
    if (timed_all) {
      const double f0 = *interpolate(p, fm, f), f1 = *interpolate(p, fm, f + 1);
      const double d0 = *interpolate(p, dm, f), d1 = *interpolate(p, dm, f + 1);
      md += num(f0, 1) + " → " + num(f1, 1) + " | " + num(f1 - f0, 1) + " | " + num(d0, 1) + " → " + num(d1, 1) + " | " +
            num(d1 - d0, 1) + " | ";
    } else {
      md += "not timed | | not timed | | ";
    }
    const double e0 = *interpolate(p, es, f), e1 = *interpolate(p, es, f + 1);
    md += num(e0, 1) + " → " + num(e1, 1) + " | " + num(e1 - e0, 1) + " |\n";
  }
  md += "\nStep by step between the measured ratios:\n\n";
  md += "| from | to | extra dB | bytes per extra dB | frame ms per extra dB | decode ms per extra dB |\n"
        "|---|---|---|---|---|---|\n";
  for (size_t i = 1; i < budget.size(); ++i) {
    const Row& x = *budget[i - 1];
    const Row& y = *budget[i];
    const double db = *y.psnr_texel_db - *x.psnr_texel_db;
    if (!(db > 0)) continue;  // equal PSNR: no per-dB figure
    const double bytes = (double(*y.bytes) - double(*x.bytes)) / db;
    md += "| " + x.setting.label + " | " + y.setting.label + " | " + num(db, 2) + " | " + grouped(uint64_t(std::llround(std::max(0.0, bytes)))) +
          (bytes < 0 ? " (fewer bytes)" : "") + " | " +
          (x.frame_ms && y.frame_ms ? num((*y.frame_ms - *x.frame_ms) / db, 1) : std::string("")) + " | " +
          (x.decode_ms && y.decode_ms ? num((*y.decode_ms - *x.decode_ms) / db, 1) : std::string("")) + " |\n";
  }
  md += "\n";
  if (answered == 0) md += "Neither starting point has a measured ratio 1 dB above it.\n\n";
  return a;
}

}  // namespace wtex::bench
