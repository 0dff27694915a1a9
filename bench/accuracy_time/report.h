// Turning the measured rows into the sweep's outputs: one CSV and one
// Markdown table per knob, every row in all.csv, the Pareto front (texel
// PSNR against frame ms) and the answers to "what is the fastest setting
// that still gives D dB?" and "what does another 1 dB cost?", all computed
// from the rows.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bench/accuracy_time/measure.h"

namespace wtex::bench {

// The identity of a measurement: rows of different knobs with the same key
// (the default appears in most knobs) are the same measurement.
std::string measurement_key(const Setting& s);

std::string rows_csv(const std::vector<Row>& rows);
std::string knob_table_markdown(const std::vector<Row>& rows, const std::string& knob);

// Non-dominated rows on (frame ms lower, texel PSNR higher) among the codec
// choices (rows that change the input are left out), by increasing frame ms,
// one row per measurement.
std::vector<Row> pareto_front(const std::vector<Row>& rows);
std::string pareto_markdown(const std::vector<Row>& front);

// Piecewise-linear interpolation of `y` over `x` at `at` (x sorted ascending,
// both the same length >= 2); nullopt outside [x.front(), x.back()].
std::optional<double> interpolate(const std::vector<double>& x, const std::vector<double>& y, double at);

struct Answers {
  std::string markdown;  // the "questions" section
  // For tests: the fastest (frame ms) codec setting at or above the target.
  std::optional<Row> fastest_at_target;
};
Answers answer_questions(const std::vector<Row>& rows, double target_db);

}  // namespace wtex::bench
