// libFuzzer target for the container reader (configure with
// -DENABLE_FUZZING=ON and clang; docs/container.md, "Fuzzing"). Checksums are
// skipped so that mutated inputs reach every structural and payload check; a
// second pass with checksums on covers the default path.
#include <cstddef>
#include <cstdint>
#include <span>

#include "common/container/container_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace wc = wtex::container;
  std::span<const uint8_t> bytes(data, size);
  auto skipped = wc::parse_container(bytes, "fuzz.wtex", {wc::ChecksumPolicy::Skip});
  if (skipped.ok() && skipped->coefficients) {
    // Touch every entry an accepted file promises, as a decoder would.
    const auto& k = *skipped->coefficients;
    float sum = 0;
    for (size_t b = 0; b < k.block_count(); ++b) {
      wc::BlockInfo info = k.block(b);
      for (uint64_t e = info.first_entry; e < info.first_entry + info.entry_count; ++e) sum += k.entry_value(info, e);
    }
    volatile float sink = sum;
    (void)sink;
  }
  auto verified = wc::parse_container(bytes, "fuzz.wtex");
  (void)verified;
  return 0;
}
