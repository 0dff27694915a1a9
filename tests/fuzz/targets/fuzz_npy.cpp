// Fuzz target: the .npy reader (common/tensor/npy.h). The header parser runs
// on the bytes directly, the whole-file reader on the same bytes through an
// in-memory file. Every refusal names the file; an accepted tensor has
// exactly the element count its shape says.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

#include "common/tensor/npy.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static wtex_fuzz::MemoryFile file("fuzz.npy");
  // Tight caps so that a fuzzer-sized file can reach the limit checks too.
  wtex::NpyLimits limits;
  limits.max_header_bytes = 4096;
  limits.max_data_bytes = 1 << 20;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  auto header = wtex::parse_npy_header(bytes, "fuzz.npy", limits);
  if (!header.ok()) wtex_fuzz::require_names(header.error().message(), "fuzz.npy");
  else wtex_fuzz::require(header->data_offset <= size, "data offset past the end of the bytes");

  const auto& path = file.set(data, size);
  auto tensor = wtex::read_npy(path, limits);
  if (!tensor.ok()) {
    wtex_fuzz::require_names(tensor.error().message(), path.string());
    return 0;
  }
  wtex_fuzz::require(header.ok(), "read_npy accepted what parse_npy_header refused");
  std::visit(
      [&](const auto& t) {
        size_t count = 1;
        for (size_t extent : t.shape()) count *= extent;
        wtex_fuzz::require(t.size() == count, "element count differs from the shape");
        wtex_fuzz::require(header->data_offset + count * sizeof(*t.data()) == size, "data size differs from the file size");
      },
      *tensor);
  return 0;
}
