#include "encoder/rd/rd_sweep.h"

#include <chrono>
#include <cmath>

namespace wtex::encoder {

namespace fs = std::filesystem;

nlohmann::json RdSweep::to_json() const {
  nlohmann::json pts = nlohmann::json::array();
  for (const RdPoint& p : points)
    pts.push_back({{"method", p.method},
                   {"target_ratio", p.target_ratio},
                   {"reached", p.reached},
                   {"ratio", p.ratio},
                   {"bytes", p.bytes},
                   {"psnr_db", std::isfinite(p.psnr_db) ? nlohmann::json(p.psnr_db) : nlohmann::json("inf")},
                   {"encode_seconds", p.encode_seconds},
                   {"note", p.note}});
  return {{"session", session}, {"storage", storage}, {"raw_bytes", raw_bytes}, {"points", pts}};
}

Result<RdSweep> run_rd_sweep(const fs::path& session, const std::vector<MethodId>& methods, const std::vector<double>& ratios,
                             const EncodeOptions& base, const fs::path& scratch, const ProgressFn& progress) {
  auto sampled = sample_session(session, sampling_options(base), base.threads, progress);
  if (!sampled.ok()) return sampled.error();
  sampled.value()->images.clear();
  RdSweep sweep;
  sweep.session = session.string();
  sweep.storage = storage_name(base.storage);
  sweep.raw_bytes = sampled.value()->cache.valid_samples() * 3;
  std::error_code ec;
  fs::create_directories(scratch, ec);
  if (ec) return make_error(ErrorCode::Io, scratch.string() + ": cannot create: " + ec.message());
  size_t total = 0;
  // In paper storage model-only has one size (1-byte albedo + lobe); compact
  // storage codes its albedo lossily and so sizes it to every ratio.
  auto fixed_size_method = [&](MethodId m) { return m == MethodId::ModelOnly && base.storage == Storage::Paper; };
  for (MethodId m : methods) total += fixed_size_method(m) ? 1 : ratios.size();
  for (MethodId m : methods) {
    const bool fixed_size = fixed_size_method(m);
    const std::vector<double> targets = fixed_size ? std::vector<double>{0.0} : ratios;
    for (double r : targets) {
      EncodeOptions o = base;
      o.method = m;
      o.budget = {Budget::Kind::Ratio, fixed_size ? 1.0 : r};
      RdPoint p;
      p.method = method_name(m);
      p.target_ratio = r;
      const fs::path out = scratch / (p.method + "_" + std::to_string(static_cast<int>(r)) + ".wtex");
      const auto t0 = std::chrono::steady_clock::now();
      auto rep = encode_sampled(*sampled.value(), out, o);
      p.encode_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (rep.ok()) {
        p.reached = true;
        p.ratio = rep->ratio;
        p.bytes = rep->container_bytes;
        p.psnr_db = rep->psnr_texel_db;
      } else if (rep.error().code() == ErrorCode::InvalidArgument &&
                 rep.error().detail().find("impossible budget") != std::string::npos) {
        p.note = rep.error().detail();
      } else {
        return rep.error();
      }
      fs::remove(out, ec);
      if (progress) progress("rd " + p.method, sweep.points.size() + 1, total);
      sweep.points.push_back(p);
    }
  }
  return sweep;
}

}  // namespace wtex::encoder
