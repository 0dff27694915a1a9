#include "encoder/rd/rd_sweep.h"

#include <chrono>
#include <cmath>

#include "encoder/core/evaluation.h"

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
                   {"psnr_image_db", p.psnr_image_db ? nlohmann::json(*p.psnr_image_db) : nlohmann::json(nullptr)},
                   {"encode_seconds", p.encode_seconds},
                   {"note", p.note}});
  nlohmann::json skip = nlohmann::json::array();
  for (const RdPoint& p : skipped) skip.push_back({{"method", p.method}, {"note", p.note}});
  return {{"session", session}, {"storage", storage}, {"raw_bytes", raw_bytes}, {"points", pts}, {"skipped", skip}};
}

Result<RdSweep> run_rd_sweep(const fs::path& session, const std::vector<MethodId>& methods, const std::vector<double>& ratios,
                             const EncodeOptions& base, const fs::path& scratch, const ProgressFn& progress,
                             bool image_space) {
  auto sampled = sample_session(session, sampling_options(base), base.threads, progress);
  if (!sampled.ok()) return sampled.error();
  sampled.value()->images.clear();
  RdSweep sweep;
  sweep.session = session.string();
  sweep.storage = storage_name(base.storage);
  sweep.raw_bytes = sampled.value()->samples().valid_samples() * 3;
  const bool texel_session = sampled.value()->texel_stream != nullptr;
  if (image_space && texel_session)
    return make_error(ErrorCode::InvalidArgument, session.string() + ": --image-space: a texel session has no images");
  std::error_code ec;
  fs::create_directories(scratch, ec);
  if (ec) return make_error(ErrorCode::Io, scratch.string() + ": cannot create: " + ec.message());
  size_t total = 0;
  // In paper storage model-only has one size (1-byte albedo + lobe); compact
  // storage codes its albedo lossily and so sizes it to every ratio.
  auto fixed_size_method = [&](MethodId m) { return m == MethodId::ModelOnly && base.storage == Storage::Paper; };
  for (MethodId m : methods) total += fixed_size_method(m) || (m == MethodId::Jpeg2000 && texel_session) ? 1 : ratios.size();
  for (MethodId m : methods) {
    if (m == MethodId::Jpeg2000 && texel_session) {
      // JPEG 2000 codes view atlases: a texel session has no views to code.
      RdPoint p;
      p.method = method_name(m);
      p.note = "not applicable: a texel session has no view atlases for JPEG 2000 to code";
      if (progress) progress("rd " + p.method, sweep.points.size() + 1, total);
      sweep.skipped.push_back(p);
      continue;
    }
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
        p.note = rep->budget_note;
        if (image_space) {
          EvaluationOptions eo;
          eo.threads = base.threads;
          auto ev = evaluate_container(out, session, eo);
          if (!ev.ok()) return ev.error();
          p.psnr_image_db = ev->psnr_image_db;
        }
      } else if (rep.error().code() == ErrorCode::InvalidArgument || rep.error().code() == ErrorCode::LimitExceeded) {
        // A budget the method cannot meet, or a session beyond what its
        // container can hold (eigen-texture's view count): this point is
        // unreachable with the reason, the sweep goes on.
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
