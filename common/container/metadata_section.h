// The metadata section: one UTF-8 JSON object describing how the container
// was made and what its sampling axes mean (docs/container.md, "metadata").
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/result.h"

namespace wtex::container {

inline constexpr int kMetadataSchemaVersion = 1;

// What a sampling axis varies, which tells a viewer what moves it: the
// orbit camera (View), the light control (Light) or a slider (Other).
enum class AxisRole { View, Light, Other };
const char* axis_role_name(AxisRole role);  // "view" | "light" | "other"
// The role an axis name implies: "view…", "turntable…" and "camera…" are
// View, "light…" and "lamp…" are Light, anything else Other.
AxisRole default_axis_role(const std::string& name);

// One sampling axis of the residual tensor (axis 2 + i of the coefficient
// blocks): e.g. {"turntable_deg", "deg", periodic, [0, 10, ..., 350], view}.
struct SamplingAxis {
  std::string name;
  std::string units;
  bool periodic = false;
  std::vector<double> values;  // one per sample, finite
  AxisRole role = AxisRole::Other;
  bool operator==(const SamplingAxis&) const = default;
};

struct Metadata {
  std::string method;  // e.g. "wavelet-texture", "model-only"
  std::vector<SamplingAxis> sampling_axes;
  nlohmann::json encoder = nlohmann::json::object();     // encoder settings
  nlohmann::json provenance = nlohmann::json::object();  // tool versions, inputs, dates
  nlohmann::json extra = nlohmann::json::object();       // unknown top-level keys, kept as is
  // Written as payload major 2: a u64 text size, then the JSON text as one
  // zstd frame (compact storage; 17 kB of JSON on fish become about 3 kB).
  bool coded = false;
  bool operator==(const Metadata&) const = default;
};

inline constexpr uint16_t kMetadataCodedPayloadMajor = 2;

// JSON text of the payload, or its coded form (validated first:
// InvalidArgument on bad values).
Result<std::vector<uint8_t>> serialize_metadata(const Metadata& metadata);
// The payload major serialize_metadata's bytes need: 1, or 2 when coded.
uint16_t metadata_payload_major(const Metadata& metadata);

// Parses and validates the payload; `where` ("file: section metadata") starts
// every message. Size and nesting depth are capped before parsing.
Result<Metadata> parse_metadata(std::span<const uint8_t> payload, const std::string& where,
                                uint16_t payload_major = 1);

}  // namespace wtex::container
