// Reader and writer for NumPy's .npy format (versions 1.0, 2.0 and 3.0),
// limited to what the project exchanges: little-endian float32 ('<f4') and
// float64 ('<f8'), C order, rank 0..8. Everything else is refused with a
// named error that mentions the file, never converted silently.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "common/core/result.h"
#include "common/tensor/tensor.h"

namespace wtex {

enum class DType { Float32, Float64 };

const char* dtype_name(DType dtype);  // "float32" / "float64"
size_t dtype_size(DType dtype);

struct NpyLimits {
  uint64_t max_header_bytes = 1 << 16;   // numpy itself writes < 4 KiB headers
  uint64_t max_data_bytes = 16ull << 30;  // 16 GiB: 20x the paper's largest tensor
};

// What the header says, after strict validation.
struct NpyHeader {
  int major_version = 1;
  DType dtype = DType::Float32;
  Shape shape;
  uint64_t data_offset = 0;  // bytes from the file start to the first element
};

// Parses and validates the preamble + header dictionary found at the start of
// `bytes` (the file may be longer; only the header is examined). `name` is
// used in messages. Exposed so that tests and fuzzers can reach it directly.
Result<NpyHeader> parse_npy_header(std::string_view bytes, const std::string& name, const NpyLimits& limits = {});

// Reads a whole file. The data size implied by the header must match the
// file size exactly; it is checked before anything is allocated.
Result<AnyTensor> read_npy(const std::filesystem::path& path, const NpyLimits& limits = {});

// A validated float32 .npy file opened for reading slices along its first
// axis, without loading it whole (texel-session tensors of gigabytes). The
// header and the file size are checked once, at open.
class NpySliceReader {
 public:
  // Unsupported for float64 files; InvalidArgument for rank 0.
  static Result<NpySliceReader> open(const std::filesystem::path& path, const NpyLimits& limits = {});

  NpySliceReader();
  ~NpySliceReader();
  NpySliceReader(NpySliceReader&&) noexcept;
  NpySliceReader& operator=(NpySliceReader&&) noexcept;

  const NpyHeader& header() const;
  size_t slices() const { return slices_; }
  size_t slice_elements() const { return slice_elements_; }  // product of shape[1..]
  // Reads slices [first, first + count) into `out` (count × slice_elements()
  // floats). OutOfBounds past the last slice; Io naming the file on a failed read.
  Status read(size_t first, size_t count, float* out);

 private:
  struct File;
  std::unique_ptr<File> file_;
  std::string name_;
  size_t slices_ = 0, slice_elements_ = 0;
};

// Reads a file that must hold element type T (an Unsupported error names the
// dtype found otherwise).
template <typename T>
Result<Tensor<T>> read_npy_as(const std::filesystem::path& path, const NpyLimits& limits = {});

// Builds the preamble + padded header for a C-ordered array. major_version 1
// (header < 64 KiB) or 2. Exposed so tests can craft files.
Result<std::string> encode_npy_header(DType dtype, const Shape& shape, int major_version = 1);

// Writes atomically (temp file + rename): a failure leaves no partial file.
// `sync` false skips the fsync before the rename (AtomicFileWriter::commit).
template <typename T>
Status write_npy(const std::filesystem::path& path, const Tensor<T>& tensor, bool sync = true);
Status write_npy(const std::filesystem::path& path, const AnyTensor& tensor);

}  // namespace wtex
