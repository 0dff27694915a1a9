#include "bench/accuracy_time/measure.h"

#include <cstdio>
#include <fstream>

#include "bench/accuracy_time/float16_container.h"
#include "bench/accuracy_time/scene_variants.h"
#include "bench/accuracy_time/subprocess.h"
#include "common/core/atomic_file.h"

namespace wtex::bench {

namespace fs = std::filesystem;

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) {
    if (!s.empty()) s += ' ';
    s += x;
  }
  return s;
}

// A number the program must have written; its absence is an error naming the file.
Result<double> number_field(const nlohmann::json& j, const char* key, const fs::path& file) {
  if (!j.contains(key) || !j[key].is_number())
    return make_error(ErrorCode::InvalidData, file.string() + ": missing number '" + key + "'");
  return j[key].get<double>();
}

}  // namespace

Result<nlohmann::json> read_json_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return make_error(ErrorCode::NotFound, path.string() + ": not written");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    return make_error(ErrorCode::InvalidData, path.string() + ": not valid JSON: " + e.what());
  }
}

fs::path Measurer::next_path(const std::string& stem) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%03d_", ++counter_);
  return o_.work / (buf + stem);
}

Result<Measurer::Simulated> Measurer::simulated(const std::string& variant) {
  if (auto it = simulated_.find(variant); it != simulated_.end()) return it->second;
  if (o_.scene.empty())
    return make_error(ErrorCode::InvalidArgument, "the effects knob needs the scene file (--scene SCENE.json)");
  auto scene = read_scene(o_.scene);
  if (!scene) return scene.error();
  auto v = make_effect_variant(scene.value(), o_.scene, variant, o_.interreflection_samples);
  if (!v) return v.error();
  const fs::path stem = next_path("scene-" + variant_slug(variant));
  const fs::path scene_file = stem.string() + ".json", session = stem.string() + "-session";
  auto st = write_file_atomic(scene_file, v->dump(2) + "\n");
  if (!st) return st.error();
  std::vector<std::string> args = {scene_file.string(), "-o", session.string(), "--quiet", "--force"};
  if (o_.threads > 0) args.insert(args.end(), {"--threads", std::to_string(o_.threads)});
  auto run = run_program({o_.programs.simulate, args, stem.string() + "-simulate"});
  if (!run) return run.error();
  auto stats = read_json_file(session / "simulate_stats.json");
  if (!stats) return stats.error();
  auto total = number_field(stats.value(), "total_seconds", session / "simulate_stats.json");
  if (!total) return total.error();
  Simulated s{session, total.value(), ""};
  // The stages an effect adds (docs/scene.md, simulate_stats.json).
  if (stats->contains("seconds") && (*stats)["seconds"].is_object()) {
    for (const char* stage : {"shadows", "interreflection", "effect.noise"}) {
      if (!(*stats)["seconds"].contains(stage) || !(*stats)["seconds"][stage].is_number()) continue;
      if (!s.split.empty()) s.split += ", ";
      s.split += std::string(stage) + " " + fixed((*stats)["seconds"][stage].get<double>(), 2) + " s";
    }
  }
  log("  simulate " + fixed(s.seconds, 2) + " s (" + (s.split.empty() ? "no effect stages" : s.split) + ")");
  simulated_[variant] = s;
  return s;
}

void Measurer::drop_variant(const std::string& variant) {
  auto it = simulated_.find(variant);
  if (it == simulated_.end()) return;
  std::error_code ec;
  fs::remove_all(it->second.session, ec);
  simulated_.erase(it);
}

Result<Measurer::Encoded> Measurer::encoded(const fs::path& session, const std::string& input,
                                            const std::vector<std::string>& args) {
  const std::string key = input + "|" + join(args);
  if (auto it = encoded_.find(key); it != encoded_.end()) return it->second;
  const fs::path stem = next_path("encode");
  const fs::path container = stem.string() + ".wtex", timings = stem.string() + "-timings.json";
  // --force here and below: a kept --work folder of an earlier run holds the
  // same numbered names, which are this bench's own scratch.
  std::vector<std::string> a = {session.string(), "-o", container.string(), "--quiet", "--timings", timings.string(),
                                "--force"};
  a.insert(a.end(), args.begin(), args.end());
  if (o_.threads > 0) a.insert(a.end(), {"--threads", std::to_string(o_.threads)});
  auto run = run_program({o_.programs.encode, a, stem.string() + "-encode"});
  if (!run) return run.error();
  auto j = read_json_file(timings);
  if (!j) return j.error();
  if (!j->contains("stages") || !(*j)["stages"].is_array())
    return make_error(ErrorCode::InvalidData, timings.string() + ": missing 'stages'");
  Encoded e{container, 0, 0};
  for (const auto& s : (*j)["stages"]) e.encode_s += s.value("seconds", 0.0);
  e.coefficients_kept = j->value("coefficients_kept", uint64_t(0));
  log("  encode " + fixed(e.encode_s, 2) + " s (" + join(args) + ")");
  encoded_[key] = e;
  return e;
}

Result<fs::path> Measurer::float16_copy(const fs::path& container) {
  if (auto it = float16_.find(container.string()); it != float16_.end()) return it->second;
  const fs::path out = next_path("float16.wtex");
  auto stats = write_float16_copy(container, out);
  if (!stats) return stats.error();
  log("  float16 copy: " + std::to_string(stats->coefficients) + " coefficients, " + std::to_string(stats->clamped) +
      " clamped, " + std::to_string(stats->flushed_zero) + " flushed to 0, max |error| " + fixed(stats->max_abs_error * 255, 4) +
      " (8-bit units)");
  float16_[container.string()] = out;
  return out;
}

Result<nlohmann::json> Measurer::evaluated(const fs::path& container, const fs::path& session, double budget) {
  const std::string key = container.string() + "|" + std::to_string(budget);
  if (auto it = evaluated_.find(key); it != evaluated_.end()) return it->second;
  const fs::path stem = next_path("eval");
  const fs::path json = stem.string() + ".json";
  std::vector<std::string> a = {container.string(), session.string(), "--json", json.string(), "--budget",
                                std::to_string(budget), "--force"};
  if (o_.threads > 0) a.insert(a.end(), {"--threads", std::to_string(o_.threads)});
  auto run = run_program({o_.programs.eval, a, stem.string() + "-eval"});
  if (!run) return run.error();
  auto j = read_json_file(json);
  if (!j) return j.error();
  for (const char* k : {"psnr_db", "psnr_image_db", "bytes", "ratio"}) {
    auto v = number_field(j.value(), k, json);
    if (!v) return v.error();
  }
  log("  eval " + fixed(run->wall_seconds, 1) + " s: " + fixed((*j)["psnr_db"].get<double>(), 2) + " dB texel, " +
      fixed((*j)["psnr_image_db"].get<double>(), 2) + " dB image, " + std::to_string((*j)["bytes"].get<uint64_t>()) +
      " bytes");
  evaluated_[key] = j.value();
  return j;
}

Result<Measurer::Viewed> Measurer::viewed(const fs::path& container, double budget, bool float16) {
  const std::string key = container.string() + "|" + std::to_string(budget) + (float16 ? "|f16" : "");
  if (auto it = viewed_.find(key); it != viewed_.end()) return it->second;
  const fs::path stem = next_path("view");
  const fs::path timings = stem.string() + "-timings.json", frames = stem.string() + ".png";
  std::vector<std::string> a = {container.string(), "--headless", "--out", frames.string(),
                                "--width", std::to_string(o_.view_width), "--height", std::to_string(o_.view_height),
                                "--azimuth", std::to_string(o_.view_start_azimuth),
                                "--frames", std::to_string(o_.view_frames), "--budget", std::to_string(budget),
                                "--timings", timings.string(), "--force"};
  if (o_.validation) a.push_back("--validation");
  if (!o_.device.empty()) a.insert(a.end(), {"--device", o_.device});
  if (float16) a.insert(a.end(), o_.view_float16_args.begin(), o_.view_float16_args.end());
  auto run = run_program({o_.programs.view, a, stem.string() + "-view"});
  // The frames are not needed, only the timings: remove them either way.
  for (uint32_t i = 0; i < o_.view_frames; ++i) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "_%04u.png", i);
    std::error_code ec;
    fs::remove(stem.string() + suffix, ec);
  }
  if (!run) return run.error();
  auto j = read_json_file(timings);
  if (!j) return j.error();
  Viewed v;
  auto decode = number_field(j.value(), "decode_ms_median", timings);
  auto draw = number_field(j.value(), "draw_ms_median", timings);
  auto frame = number_field(j.value(), "frame_ms_median", timings);
  auto table = number_field(j.value(), "table_ms_median", timings);
  if (!decode) return decode.error();
  if (!draw) return draw.error();
  if (!frame) return frame.error();
  if (!table) return table.error();
  v.decode_ms = decode.value();
  v.draw_ms = draw.value();
  v.frame_ms = frame.value();
  v.table_ms = table.value();
  v.device = j->value("device", "");
  log("  view " + fixed(run->wall_seconds, 1) + " s: decode " + fixed(v.decode_ms, 1) + " ms, frame " +
      fixed(v.frame_ms, 1) + " ms (" + v.device + ")");
  viewed_[key] = v;
  return v;
}

Result<Row> Measurer::measure(const Setting& s) {
  Row row;
  row.setting = s;
  fs::path session = o_.session;
  if (!s.input.empty()) {
    auto sim = simulated(s.input);
    if (!sim) return sim.error();
    session = sim->session;
    row.simulate_s = sim->seconds;
    row.simulate_split = sim->split;
  }
  auto enc = encoded(session, s.input, s.encode_args);
  if (!enc) return enc.error();
  row.encode_s = enc->encode_s;
  row.coefficients_kept = enc->coefficients_kept;

  fs::path decoded = enc->container;
  if (s.precision == Precision::Float16) {
    auto copy = float16_copy(enc->container);
    if (!copy) return copy.error();
    decoded = copy.value();
  }
  auto ev = evaluated(decoded, session, s.decode_budget);
  if (!ev) return ev.error();
  row.psnr_texel_db = (*ev)["psnr_db"].get<double>();
  row.psnr_image_db = (*ev)["psnr_image_db"].get<double>();
  if (ev->contains("albedo_psnr_db") && (*ev)["albedo_psnr_db"].is_number())
    row.albedo_psnr_db = (*ev)["albedo_psnr_db"].get<double>();
  if (s.precision == Precision::Float16) {
    // Storage is unchanged by the decode precision: bytes of the real container.
    auto orig = evaluated(enc->container, session, s.decode_budget);
    if (!orig) return orig.error();
    row.bytes = (*orig)["bytes"].get<uint64_t>();
    row.ratio = (*orig)["ratio"].get<double>();
  } else {
    row.bytes = (*ev)["bytes"].get<uint64_t>();
    row.ratio = (*ev)["ratio"].get<double>();
  }

  const bool timed = s.precision == Precision::Float32 || !o_.view_float16_args.empty();
  if (timed) {
    auto vw = viewed(enc->container, s.decode_budget, s.precision == Precision::Float16);
    if (!vw) return vw.error();
    row.decode_ms = vw->decode_ms;
    row.draw_ms = vw->draw_ms;
    row.frame_ms = vw->frame_ms;
    row.table_ms = vw->table_ms;
    row.device = vw->device;
  } else {
    row.note = "float16 emulated on the CPU (coefficients rounded to binary16, decoded by wtex-eval); wtex-view has no "
               "float16 decode, so no timing";
  }
  row.ok = true;
  return row;
}

}  // namespace wtex::bench
