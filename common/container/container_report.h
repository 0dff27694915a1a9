// What wtex-inspect prints: a JSON description of a container's header,
// section table (with per-section checksum status) and section summaries,
// and a plain-text rendering of the same description.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "common/container/container_layout.h"
#include "common/container/container_reader.h"
#include "common/core/result.h"

namespace wtex::container {

// {"file", "ok", "header", "sections", "summary", "error"}: `layout` and
// `view` are null when parsing stopped before them; `error` is the error
// that stopped it (null for a good file).
nlohmann::json describe_container(const std::string& name, const ContainerLayout* layout, const ContainerView* view,
                                  const Error* error);

// The header, section table and summaries as text; the error (if any) is
// left to the caller, which prints it on stderr.
std::string format_report_text(const nlohmann::json& report);

}  // namespace wtex::container
