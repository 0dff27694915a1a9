// Fuzz target: the .wtex container reader (docs/container.md). Checksums are
// skipped on a first pass so that mutated inputs reach every structural and
// payload check; a second pass with checksums on covers the default path.
// An accepted file must be internally consistent (every entry a block
// promises is readable) and survive the wtex-inspect report; every refusal
// must name the file.
#include <cstddef>
#include <cstdint>
#include <span>

#include "common/container/container_reader.h"
#include "common/container/container_report.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace wc = wtex::container;
  const std::string name = "fuzz.wtex";
  std::span<const uint8_t> bytes(data, size);
  auto skipped = wc::parse_container(bytes, name, {wc::ChecksumPolicy::Skip});
  if (!skipped.ok()) {
    wtex_fuzz::require_names(skipped.error().message(), name);
  } else {
    if (skipped->coefficients) {
      // Touch every entry an accepted file promises, as a decoder would.
      const auto& k = *skipped->coefficients;
      float sum = 0;
      for (size_t b = 0; b < k.block_count(); ++b) {
        wc::BlockInfo info = k.block(b);
        wtex_fuzz::require(info.first_entry + info.entry_count <= k.entry_count(), "block overruns entries");
        wtex_fuzz::require(info.face < skipped->mesh.face_count(), "block names a face that does not exist");
        for (uint64_t e = info.first_entry; e < info.first_entry + info.entry_count; ++e) sum += k.entry_value(info, e);
      }
      volatile float sink = sum;
      (void)sink;
    }
    const auto report = wc::describe_container(name, &skipped->layout, &*skipped, nullptr);
    (void)wc::format_report_text(report);
  }
  auto verified = wc::parse_container(bytes, name);
  if (!verified.ok()) wtex_fuzz::require_names(verified.error().message(), name);
  return 0;
}
