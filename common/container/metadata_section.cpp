#include "common/container/metadata_section.h"

#include <cmath>
#include <cstring>

#include "common/container/limits.h"
#include "common/container/zstd_frame.h"

namespace wtex::container {

const char* axis_role_name(AxisRole role) {
  switch (role) {
    case AxisRole::View: return "view";
    case AxisRole::Light: return "light";
    case AxisRole::Other: return "other";
  }
  return "other";
}

AxisRole default_axis_role(const std::string& name) {
  auto starts = [&](const char* prefix) { return name.rfind(prefix, 0) == 0; };
  if (starts("view") || starts("turntable") || starts("camera")) return AxisRole::View;
  if (starts("light") || starts("lamp")) return AxisRole::Light;
  return AxisRole::Other;
}

namespace {

using nlohmann::json;

// Deepest [ / { nesting outside strings. Checked before nlohmann parses, so a
// hostile "[[[[…" cannot exhaust the stack of anything that walks the tree.
int json_nesting_depth(std::span<const uint8_t> text) {
  int depth = 0;
  int deepest = 0;
  bool in_string = false;
  bool escaped = false;
  for (uint8_t c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') deepest = std::max(deepest, ++depth);
    else if (c == ']' || c == '}') --depth;
  }
  return deepest;
}

Error bad(ErrorCode code, const std::string& where, const std::string& what) {
  return make_error(code, where + ": " + what);
}

Status validate(const Metadata& m, const std::string& where, ErrorCode code) {
  if (m.method.empty()) return bad(code, where, "\"method\" is empty");
  if (m.sampling_axes.size() > limits::kMaxSamplingAxes)
    return bad(ErrorCode::LimitExceeded, where,
               std::to_string(m.sampling_axes.size()) + " sampling axes, above the limit of " +
                   std::to_string(limits::kMaxSamplingAxes));
  for (size_t i = 0; i < m.sampling_axes.size(); ++i) {
    const SamplingAxis& a = m.sampling_axes[i];
    std::string at = "sampling_axes[" + std::to_string(i) + "]";
    if (a.name.empty()) return bad(code, where, at + ".name is empty");
    if (a.values.empty()) return bad(code, where, at + ".values is empty");
    if (a.values.size() > limits::kMaxAxisValues)
      return bad(ErrorCode::LimitExceeded, where,
                 at + ".values has " + std::to_string(a.values.size()) + " entries, above the limit of " +
                     std::to_string(limits::kMaxAxisValues));
    for (size_t k = 0; k < a.values.size(); ++k)
      if (!std::isfinite(a.values[k]))
        return bad(code, where, at + ".values[" + std::to_string(k) + "] is not finite");
  }
  if (!m.encoder.is_object()) return bad(code, where, "\"encoder\" is not an object");
  if (!m.provenance.is_object()) return bad(code, where, "\"provenance\" is not an object");
  if (!m.extra.is_object()) return bad(code, where, "extra keys are not an object");
  return ok_status();
}

const char* const kKnownKeys[] = {"schema", "schema_version", "method", "sampling_axes", "encoder", "provenance"};

bool is_known_key(const std::string& key) {
  for (const char* k : kKnownKeys)
    if (key == k) return true;
  return false;
}

Result<std::string> get_string(const json& obj, const char* key, const std::string& where, const std::string& at,
                               bool required) {
  auto it = obj.find(key);
  if (it == obj.end()) {
    if (required) return bad(ErrorCode::InvalidData, where, at + "\"" + key + "\" is missing");
    return std::string();
  }
  if (!it->is_string()) return bad(ErrorCode::InvalidData, where, at + "\"" + key + "\" is not a string");
  return it->get<std::string>();
}

}  // namespace

Result<std::vector<uint8_t>> serialize_metadata(const Metadata& m) {
  WTEX_TRY(validate(m, "metadata", ErrorCode::InvalidArgument));
  json doc = m.extra;
  doc["schema"] = "wtex-metadata";
  doc["schema_version"] = kMetadataSchemaVersion;
  doc["method"] = m.method;
  json axes = json::array();
  for (const SamplingAxis& a : m.sampling_axes)
    axes.push_back({{"name", a.name},
                    {"units", a.units},
                    {"periodic", a.periodic},
                    {"values", a.values},
                    {"role", axis_role_name(a.role)}});
  doc["sampling_axes"] = std::move(axes);
  doc["encoder"] = m.encoder;
  doc["provenance"] = m.provenance;
  std::string text;
  try {
    text = doc.dump(1);
  } catch (const json::exception& e) {  // strings that are not valid UTF-8
    return bad(ErrorCode::InvalidArgument, "metadata", std::string("cannot write JSON: ") + e.what());
  }
  if (text.size() > limits::kMaxMetadataBytes)
    return bad(ErrorCode::LimitExceeded, "metadata",
               "JSON is " + std::to_string(text.size()) + " bytes, above the limit of " +
                   std::to_string(limits::kMaxMetadataBytes));
  if (!m.coded) return std::vector<uint8_t>(text.begin(), text.end());
  const std::span<const uint8_t> raw(reinterpret_cast<const uint8_t*>(text.data()), text.size());
  auto frame = zstd_compress(raw, 9);
  if (!frame.ok()) return frame.error();
  std::vector<uint8_t> out(8);
  const uint64_t n = text.size();
  std::memcpy(out.data(), &n, 8);  // little-endian, as every container integer
  out.insert(out.end(), frame->begin(), frame->end());
  return out;
}

uint16_t metadata_payload_major(const Metadata& m) { return m.coded ? kMetadataCodedPayloadMajor : 1; }

Result<Metadata> parse_metadata(std::span<const uint8_t> payload, const std::string& where, uint16_t payload_major) {
  if (payload_major == kMetadataCodedPayloadMajor) {
    uint64_t n = 0;
    if (payload.size() < 8) return bad(ErrorCode::Truncated, where, "coded metadata: no text size");
    std::memcpy(&n, payload.data(), 8);
    // Capped before anything is allocated.
    if (n > limits::kMaxMetadataBytes)
      return bad(ErrorCode::LimitExceeded, where,
                 "JSON is " + std::to_string(n) + " bytes, above the limit of " +
                     std::to_string(limits::kMaxMetadataBytes));
    auto text = zstd_decompress(payload.subspan(8), n, where + ": coded metadata");
    if (!text.ok()) return text.error();
    auto m = parse_metadata(text.value(), where, 1);
    if (m.ok()) m->coded = true;
    return m;
  }
  if (payload.size() > limits::kMaxMetadataBytes)
    return bad(ErrorCode::LimitExceeded, where,
               "JSON is " + std::to_string(payload.size()) + " bytes, above the limit of " +
                   std::to_string(limits::kMaxMetadataBytes));
  if (json_nesting_depth(payload) > limits::kMaxJsonDepth)
    return bad(ErrorCode::LimitExceeded, where,
               "JSON nests deeper than " + std::to_string(limits::kMaxJsonDepth) + " levels");
  json doc = json::parse(payload.begin(), payload.end(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return bad(ErrorCode::InvalidData, where, "malformed JSON (or not UTF-8)");
  if (!doc.is_object()) return bad(ErrorCode::InvalidData, where, "JSON is not an object");

  auto schema = get_string(doc, "schema", where, "", true);
  if (!schema) return schema.error();
  if (*schema != "wtex-metadata")
    return bad(ErrorCode::InvalidData, where, "\"schema\" is \"" + *schema + "\", not \"wtex-metadata\"");
  auto sv = doc.find("schema_version");
  if (sv == doc.end() || !sv->is_number_integer())
    return bad(ErrorCode::InvalidData, where, "\"schema_version\" is missing or not an integer");
  // Newer schema versions only add keys, so they stay readable.
  if (sv->get<int64_t>() < 1) return bad(ErrorCode::InvalidData, where, "\"schema_version\" is below 1");

  Metadata m;
  auto method = get_string(doc, "method", where, "", true);
  if (!method) return method.error();
  m.method = *method;

  auto axes = doc.find("sampling_axes");
  if (axes == doc.end() || !axes->is_array())
    return bad(ErrorCode::InvalidData, where, "\"sampling_axes\" is missing or not an array");
  if (axes->size() > limits::kMaxSamplingAxes)
    return bad(ErrorCode::LimitExceeded, where,
               std::to_string(axes->size()) + " sampling axes, above the limit of " +
                   std::to_string(limits::kMaxSamplingAxes));
  for (size_t i = 0; i < axes->size(); ++i) {
    const json& a = (*axes)[i];
    std::string at = "sampling_axes[" + std::to_string(i) + "].";
    if (!a.is_object()) return bad(ErrorCode::InvalidData, where, at.substr(0, at.size() - 1) + " is not an object");
    SamplingAxis axis;
    auto name = get_string(a, "name", where, at, true);
    if (!name) return name.error();
    auto units = get_string(a, "units", where, at, false);
    if (!units) return units.error();
    axis.name = *name;
    axis.units = *units;
    auto periodic = a.find("periodic");
    if (periodic == a.end() || !periodic->is_boolean())
      return bad(ErrorCode::InvalidData, where, at + "periodic is missing or not a boolean");
    axis.periodic = periodic->get<bool>();
    auto values = a.find("values");
    if (values == a.end() || !values->is_array())
      return bad(ErrorCode::InvalidData, where, at + "values is missing or not an array");
    if (values->size() > limits::kMaxAxisValues)
      return bad(ErrorCode::LimitExceeded, where,
                 at + "values has " + std::to_string(values->size()) + " entries, above the limit of " +
                     std::to_string(limits::kMaxAxisValues));
    for (size_t k = 0; k < values->size(); ++k) {
      if (!(*values)[k].is_number())
        return bad(ErrorCode::InvalidData, where, at + "values[" + std::to_string(k) + "] is not a number");
      axis.values.push_back((*values)[k].get<double>());
    }
    // Files written before roles were recorded: the role the name implies.
    auto role = get_string(a, "role", where, at, false);
    if (!role) return role.error();
    if (role->empty()) axis.role = default_axis_role(axis.name);
    else if (*role == "view") axis.role = AxisRole::View;
    else if (*role == "light") axis.role = AxisRole::Light;
    else if (*role == "other") axis.role = AxisRole::Other;
    else return bad(ErrorCode::InvalidData, where, at + "role \"" + *role + "\" is not view, light or other");
    m.sampling_axes.push_back(std::move(axis));
  }
  for (const char* key : {"encoder", "provenance"}) {
    auto it = doc.find(key);
    if (it == doc.end()) continue;
    if (!it->is_object()) return bad(ErrorCode::InvalidData, where, std::string("\"") + key + "\" is not an object");
    (std::string(key) == "encoder" ? m.encoder : m.provenance) = *it;
  }
  for (auto it = doc.begin(); it != doc.end(); ++it)
    if (!is_known_key(it.key())) m.extra[it.key()] = it.value();
  WTEX_TRY(validate(m, where, ErrorCode::InvalidData));
  return m;
}

}  // namespace wtex::container
