#include "encoder/core/encode_report.h"

#include <cmath>

namespace wtex::encoder {

nlohmann::json EncodeReport::to_json() const {
  nlohmann::json j;
  j["method"] = method;
  j["storage"] = storage;
  nlohmann::json st = nlohmann::json::array();
  double total = 0;
  for (const auto& s : stages) {
    st.push_back({{"stage", s.stage}, {"seconds", s.seconds}});
    total += s.seconds;
  }
  j["stages"] = st;
  j["total_seconds"] = total;
  j["faces"] = faces;
  j["sample_store"] = sample_store;
  j["sample_file_bytes"] = sample_file_bytes;
  j["grid_points"] = grid_points;
  j["valid_samples"] = valid_samples;
  j["raw_bytes"] = raw_bytes;
  j["container_bytes"] = container_bytes;
  j["file_bytes"] = file_bytes;
  j["ratio"] = ratio;
  j["coefficients_kept"] = coefficients_kept;
  j["coefficients_total"] = coefficients_total;
  j["dropped_energy"] = dropped_energy;
  j["psnr_texel_db"] = std::isfinite(psnr_texel_db) ? nlohmann::json(psnr_texel_db) : nlohmann::json("inf");
  j["specular"] = {{"ks", {specular.ks.r, specular.ks.g, specular.ks.b}},
                   {"sigma", specular.sigma},
                   {"has_specular", specular.has_specular},
                   {"sigma_determined", specular.sigma_determined},
                   {"iterations", specular.iterations},
                   {"initial_rms", specular.initial_rms},
                   {"final_rms", specular.final_rms},
                   {"samples", specular.samples},
                   {"note", specular.note}};
  j["albedo_texels_filled"] = albedo_texels_filled;
  j["shadow_rays"] = shadow_rays;
  j["saturated_samples"] = saturated_samples;
  j["depth_rays"] = depth_rays;
  j["depth_edge_samples"] = depth_edge_samples;
  j["masked_samples"] = masked_samples;
  j["budget_iterations"] = budget_iterations;
  if (!budget_note.empty()) j["budget_note"] = budget_note;
  return j;
}

StageClock::StageClock(EncodeReport& report, std::string stage)
    : report_(report), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}

StageClock::~StageClock() {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  report_.stages.push_back({stage_, seconds});
}

}  // namespace wtex::encoder
