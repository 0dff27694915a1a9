// Measuring one sweep setting with the real programs: wtex-simulate (scene
// variants only), wtex-encode --timings, wtex-eval --json and
// wtex-view --headless --timings. Results are cached by what determines
// them, so settings that share an encode (the default appears in several
// knobs) encode once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/accuracy_time/sweep_plan.h"
#include "common/core/result.h"

namespace wtex::bench {

struct Programs {
  std::filesystem::path simulate, encode, eval, view;
};

struct MeasureOptions {
  Programs programs;
  std::filesystem::path session;     // the session given on the command line
  std::filesystem::path scene;       // for the effects knob; empty: none
  std::filesystem::path work;        // scratch: containers, logs, variant sessions
  uint32_t view_width = 1280, view_height = 720;
  uint32_t view_frames = 6;          // new views per wtex-view run (median reported)
  double view_start_azimuth = 3.7;   // between captured turntable samples
  bool validation = false;           // wtex-view --validation
  std::string device;                // wtex-view --device
  int threads = 0;                   // wtex-simulate/encode/eval --threads (0: all cores)
  int interreflection_samples = 16;
  // wtex-view flags that make it decode coefficients in float16, when it has
  // such an option; empty: float16 is emulated on the CPU and not timed.
  std::vector<std::string> view_float16_args;
};

struct Row {
  Setting setting;
  bool ok = false;
  bool not_run = false;  // left out by --time-limit (failure says so)
  std::string failure;   // the program's error, when !ok
  std::optional<double> psnr_texel_db, psnr_image_db, albedo_psnr_db;
  std::optional<uint64_t> bytes, coefficients_kept;
  std::optional<double> ratio;
  std::optional<double> encode_s;                     // sum of wtex-encode's stages
  std::optional<double> decode_ms, draw_ms, frame_ms, table_ms;  // wtex-view medians
  std::optional<double> simulate_s;                   // effects knob: wtex-simulate total
  std::string simulate_split;                         // effects knob: seconds per effect stage
  std::string device;
  std::string note;
};

class Measurer {
 public:
  explicit Measurer(MeasureOptions options) : o_(std::move(options)) {}
  // Measures one setting. An error means a program failed (or its output
  // could not be read); the message names the program and the command.
  Result<Row> measure(const Setting& setting);
  // Removes a scene variant's simulated session (large) once it is measured.
  void drop_variant(const std::string& variant);
  const MeasureOptions& options() const { return o_; }
  // Progress lines ("  encode 4.1 s") go here.
  std::function<void(const std::string&)> log = [](const std::string&) {};

 private:
  struct Encoded {
    std::filesystem::path container;
    double encode_s = 0;
    uint64_t coefficients_kept = 0;
  };
  struct Simulated {
    std::filesystem::path session;
    double seconds = 0;
    std::string split;
  };
  struct Viewed {
    double decode_ms = 0, draw_ms = 0, frame_ms = 0, table_ms = 0;
    std::string device;
  };
  Result<Simulated> simulated(const std::string& variant);
  Result<Encoded> encoded(const std::filesystem::path& session, const std::string& input,
                          const std::vector<std::string>& args);
  Result<std::filesystem::path> float16_copy(const std::filesystem::path& container);
  Result<nlohmann::json> evaluated(const std::filesystem::path& container, const std::filesystem::path& session,
                                   double budget);
  Result<Viewed> viewed(const std::filesystem::path& container, double budget, bool float16);
  std::filesystem::path next_path(const std::string& stem);

  MeasureOptions o_;
  int counter_ = 0;
  std::map<std::string, Simulated> simulated_;
  std::map<std::string, Encoded> encoded_;
  std::map<std::string, std::filesystem::path> float16_;
  std::map<std::string, nlohmann::json> evaluated_;
  std::map<std::string, Viewed> viewed_;
};

// Reads a JSON file a program wrote (error names the file).
Result<nlohmann::json> read_json_file(const std::filesystem::path& path);

}  // namespace wtex::bench
