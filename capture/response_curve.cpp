// sRGB or tabulated camera response (see response_curve.h).
#include "capture/response_curve.h"

#include <algorithm>
#include <cmath>

#include "common/core/atomic_file.h"
#include "common/image/srgb.h"

namespace wtex::capture {

namespace {

// An encoded value this close to 1 is the top 8-bit code (254.5 / 255).
constexpr float kClippedLevel = 254.5f / 255.0f;

}  // namespace

ResponseCurve ResponseCurve::srgb() { return ResponseCurve(); }

Result<ResponseCurve> ResponseCurve::load(const std::filesystem::path& path) {
  auto text = read_file(path, 16u << 20);
  if (!text) return text.error();
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded()) return make_error(ErrorCode::InvalidData, path.string() + ": not valid JSON");
  auto r = from_json(j, path.string());
  if (!r) return r.error();
  r->file_ = path.string();
  return r;
}

Result<ResponseCurve> ResponseCurve::from_json(const nlohmann::json& j, const std::string& what) {
  auto bad = [&](const std::string& m) { return make_error(ErrorCode::InvalidData, what + ": " + m); };
  if (!j.is_object()) return bad("expected a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "schema" && it.key() != "linear" && it.key() != "source") return bad(it.key() + ": unknown field");
  const nlohmann::json expected_schema = {{"name", "wavetex-response"}, {"version", 1}};
  if (!j.contains("schema") || j["schema"] != expected_schema)
    return make_error(ErrorCode::BadMagic, what + ": schema must be {\"name\": \"wavetex-response\", \"version\": 1}");
  if (!j.contains("linear") || !j["linear"].is_array() || j["linear"].empty())
    return bad("linear: required non-empty array");
  const nlohmann::json& lin = j["linear"];
  std::array<const nlohmann::json*, 3> curves{};
  if (lin[0].is_array()) {
    if (lin.size() != 3) return bad("linear: expected one curve or three (R, G, B), got " + std::to_string(lin.size()));
    for (int c = 0; c < 3; ++c) curves[static_cast<size_t>(c)] = &lin[static_cast<size_t>(c)];
  } else {
    curves = {&lin, &lin, &lin};
  }
  ResponseCurve r;
  r.srgb_ = false;
  for (size_t c = 0; c < 3; ++c) {
    const nlohmann::json& curve = *curves[c];
    const std::string path = lin[0].is_array() ? "linear[" + std::to_string(c) + "]" : "linear";
    if (!curve.is_array() || curve.size() < 2 || curve.size() > 65536)
      return bad(path + ": expected 2..65536 numbers");
    for (size_t k = 0; k < curve.size(); ++k) {
      if (!curve[k].is_number()) return bad(path + "[" + std::to_string(k) + "]: expected a number");
      const double v = curve[k].get<double>();
      if (!std::isfinite(v)) return bad(path + "[" + std::to_string(k) + "]: not finite");
      // Compared as stored (float), so a flat run of equal values is accepted.
      if (k > 0 && static_cast<float>(v) < r.samples_[c].back())
        return bad(path + "[" + std::to_string(k) + "]: the curve must not decrease (" + std::to_string(v) + " after " +
                   std::to_string(r.samples_[c].back()) + ")");
      r.samples_[c].push_back(static_cast<float>(v));
    }
  }
  return r;
}

float ResponseCurve::to_linear(int c, float encoded) const {
  const float e = std::clamp(encoded, 0.0f, 1.0f);
  if (srgb_) return srgb_to_linear(e);
  const std::vector<float>& s = samples_[static_cast<size_t>(c)];
  // s.size() >= 2 (from_json), so the segment count is >= 1.
  const float pos = e * static_cast<float>(s.size() - 1);
  const size_t k = std::min(static_cast<size_t>(pos), s.size() - 2);
  const float t = pos - static_cast<float>(k);
  return s[k] + (s[k + 1] - s[k]) * t;
}

size_t ResponseCurve::linearize(ImageF* image) const {
  size_t clipped = 0;
  const int ch = image->channels;
  for (size_t p = 0; p < image->pixel_count(); ++p) {
    float* px = image->data.data() + p * static_cast<size_t>(ch);
    bool top = false;
    for (int c = 0; c < ch; ++c) {
      top = top || px[c] >= kClippedLevel;
      px[c] = to_linear(std::min(c, 2), px[c]);
    }
    clipped += top ? 1 : 0;
  }
  return clipped;
}

nlohmann::json ResponseCurve::describe() const {
  if (srgb_) return {{"kind", "srgb"}, {"standard", "IEC 61966-2-1"}};
  return {{"kind", "table"}, {"file", file_}, {"samples", samples_[0].size()}};
}

}  // namespace wtex::capture
