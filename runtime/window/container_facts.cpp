#include "runtime/window/container_facts.h"

#include <cstdio>

#include "common/container/format.h"
#include "common/decode/block_decoder.h"

namespace wtex::runtime::window {

ContainerFacts container_facts(const container::ContainerView& c, const std::string& file, uint64_t file_bytes) {
  ContainerFacts f;
  f.file = file;
  f.method = c.metadata.method;
  f.file_bytes = file_bytes;
  uint64_t mesh = 0;
  const uint64_t align = c.layout.header.alignment;
  for (const container::SectionInfo& si : c.layout.sections) {
    f.sections.emplace_back(container::section_type_name(si.record.type), si.record.size);
    // As wtex-eval counts it: the mesh section with its padding (align > 0 guarded).
    if (si.record.type == static_cast<uint32_t>(container::SectionType::Mesh))
      mesh += align > 0 ? (si.record.size + align - 1) / align * align : si.record.size;
  }
  for (const auto& a : c.metadata.sampling_axes)
    f.axes.push_back(a.name + ": " + std::to_string(a.values.size()) + " samples" + (a.periodic ? ", periodic" : "") +
                     (a.units.empty() ? "" : ", " + a.units));
  f.bytes_without_mesh = file_bytes > mesh ? file_bytes - mesh : 0;
  if (c.coefficients) {
    f.entries = c.coefficients->entry_count();
    f.entry_bytes = c.coefficients->entry_bytes().size();
    f.blocks = c.coefficients->block_count();
  }
  return f;
}

std::string ratio_text(const ContainerFacts& f) {
  char buf[256];
  if (f.raw_bytes > 0 && f.bytes_without_mesh > 0)  // both > 0: the division is defined
    std::snprintf(buf, sizeof buf, "ratio %.2f:1 (raw %llu B = valid samples x 3, over %llu B without the mesh)",
                  double(f.raw_bytes) / double(f.bytes_without_mesh), static_cast<unsigned long long>(f.raw_bytes),
                  static_cast<unsigned long long>(f.bytes_without_mesh));
  else
    std::snprintf(buf, sizeof buf,
                  "ratio: needs --session (raw = the session's valid samples x 3, not recorded in the "
                  "container) over %llu B without the mesh",
                  static_cast<unsigned long long>(f.bytes_without_mesh));
  return buf;
}

BudgetFootprint budget_footprint(const container::ContainerView& c, double budget) {
  BudgetFootprint out;
  if (!c.coefficients || c.coefficients->entry_count() == 0) return out;
  const auto& cv = *c.coefficients;
  for (size_t b = 0; b < cv.block_count(); ++b) out.entries += decode::budget_entry_count(cv.block(b).entry_count, budget);
  // Bytes per entry record as uploaded (entry_count > 0 checked above).
  out.bytes = out.entries * (cv.entry_bytes().size() / cv.entry_count());
  return out;
}

}  // namespace wtex::runtime::window
