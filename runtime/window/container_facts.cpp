#include "runtime/window/container_facts.h"

#include "common/container/format.h"
#include "common/decode/block_decoder.h"

namespace wtex::runtime::window {

ContainerFacts container_facts(const container::ContainerView& c, const std::string& file, uint64_t file_bytes) {
  ContainerFacts f;
  f.file = file;
  f.method = c.metadata.method;
  f.file_bytes = file_bytes;
  uint64_t mesh = 0;
  for (const container::SectionInfo& si : c.layout.sections) {
    f.sections.emplace_back(container::section_type_name(si.record.type), si.record.size);
    if (si.record.type == static_cast<uint32_t>(container::SectionType::Mesh)) mesh += si.record.size;
  }
  uint64_t grid = 1;
  for (const auto& a : c.metadata.sampling_axes) {
    grid *= a.values.size();
    f.axes.push_back(a.name + ": " + std::to_string(a.values.size()) + " samples" + (a.periodic ? ", periodic" : "") +
                     (a.units.empty() ? "" : ", " + a.units));
  }
  uint64_t observed = 0;
  for (uint32_t flag : c.atlas.face_flags) observed += (flag & container::kFaceUnobserved) ? 0 : 1;
  const uint64_t m = c.atlas.patch_size;
  const uint64_t raw = observed * m * m * grid * 3;
  const uint64_t stored = file_bytes > mesh ? file_bytes - mesh : 0;
  f.ratio_upper_bound = stored > 0 ? double(raw) / double(stored) : 0;  // stored > 0 checked
  if (c.coefficients) {
    f.entries = c.coefficients->entry_count();
    f.entry_bytes = c.coefficients->entry_bytes().size();
    f.blocks = c.coefficients->block_count();
  }
  return f;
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
