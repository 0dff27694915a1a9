// .npy layout (numpy's format.py documents it): the magic "\x93NUMPY", one
// byte major and one byte minor version, a little-endian header length (2
// bytes in 1.0, 4 bytes in 2.0/3.0), then a Python dict literal padded with
// spaces and ended by '\n', then the raw elements.
#include "common/tensor/npy.h"

#include <bit>
#include <cstring>
#include <fstream>
#include <optional>

#include "common/core/atomic_file.h"

namespace wtex {

static_assert(std::endian::native == std::endian::little,
              "the .npy code copies '<f4'/'<f8' bytes directly and needs a little-endian host");

namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr size_t kMagicSize = 6;

Error header_error(ErrorCode code, const std::string& name, const std::string& what) {
  return make_error(code, name + ": " + what);
}

// Recursive-descent reader for the restricted dict literal numpy writes:
// {'descr': '<f4', 'fortran_order': False, 'shape': (3, 4), }
class HeaderDictParser {
 public:
  HeaderDictParser(std::string_view text, const std::string& name) : s_(text), name_(name) {}

  Result<NpyHeader> parse(NpyHeader header) {
    skip_spaces();
    if (!eat('{')) return bad("header does not start with '{'");
    std::optional<std::string> descr;
    std::optional<bool> fortran;
    std::optional<Shape> shape;
    skip_spaces();
    while (!eat('}')) {
      auto key = parse_string();
      if (!key) return key.error();
      skip_spaces();
      if (!eat(':')) return bad("expected ':' after key '" + *key + "'");
      skip_spaces();
      if (*key == "descr") {
        if (descr) return bad("key 'descr' appears twice");
        if (peek() == '[') {
          return header_error(ErrorCode::Unsupported, name_, "structured dtype (a list 'descr') is not supported; only '<f4' and '<f8'");
        }
        auto v = parse_string();
        if (!v) return v.error();
        descr = *v;
      } else if (*key == "fortran_order") {
        if (fortran) return bad("key 'fortran_order' appears twice");
        if (consume_word("True")) fortran = true;
        else if (consume_word("False")) fortran = false;
        else return bad("'fortran_order' is not True or False");
      } else if (*key == "shape") {
        if (shape) return bad("key 'shape' appears twice");
        auto v = parse_shape();
        if (!v) return v.error();
        shape = std::move(*v);
      } else {
        return bad("unexpected key '" + *key + "' in header");
      }
      skip_spaces();
      if (eat(',')) {
        skip_spaces();
        continue;
      }
      if (peek() != '}') return bad("expected ',' or '}' in header dict");
    }
    // numpy pads with spaces and ends the header with exactly one '\n'.
    while (pos_ < s_.size() && s_[pos_] == ' ') ++pos_;
    if (pos_ + 1 != s_.size() || s_[pos_] != '\n') return bad("header dict is not followed by space padding and one newline");
    if (!descr) return bad("header lacks 'descr'");
    if (!fortran) return bad("header lacks 'fortran_order'");
    if (!shape) return bad("header lacks 'shape'");
    if (*descr == "<f4") header.dtype = DType::Float32;
    else if (*descr == "<f8") header.dtype = DType::Float64;
    else {
      return header_error(ErrorCode::Unsupported, name_,
                          "dtype '" + *descr + "' is not supported; only '<f4' (float32) and '<f8' (float64) are read");
    }
    if (*fortran) {
      return header_error(ErrorCode::Unsupported, name_,
                          "Fortran-ordered array (fortran_order: True) is not supported; save it with np.ascontiguousarray");
    }
    header.shape = std::move(*shape);
    return header;
  }

 private:
  Error bad(const std::string& what) const { return header_error(ErrorCode::InvalidData, name_, what); }
  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
  bool eat(char c) {
    if (peek() != c) return false;
    ++pos_;
    return true;
  }
  void skip_spaces() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) ++pos_;
  }
  bool consume_word(std::string_view w) {
    if (s_.substr(pos_, w.size()) != w) return false;
    pos_ += w.size();
    return true;
  }
  Result<std::string> parse_string() {
    char q = peek();
    if (q != '\'' && q != '"') return bad("expected a quoted string in header");
    ++pos_;
    size_t start = pos_;
    while (pos_ < s_.size() && s_[pos_] != q) {
      if (s_[pos_] == '\\' || s_[pos_] == '\n') return bad("escape or newline inside a header string");
      ++pos_;
    }
    if (pos_ >= s_.size()) return bad("unterminated string in header");
    std::string out(s_.substr(start, pos_ - start));
    ++pos_;
    return out;
  }
  Result<Shape> parse_shape() {
    if (!eat('(')) return bad("'shape' is not a tuple");
    Shape shape;
    skip_spaces();
    while (!eat(')')) {
      size_t start = pos_;
      uint64_t v = 0;
      while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') {
        if (pos_ - start >= 18) return header_error(ErrorCode::LimitExceeded, name_, "a shape extent has more than 18 digits");
        v = v * 10 + static_cast<uint64_t>(s_[pos_] - '0');
        ++pos_;
      }
      if (pos_ == start) return bad("'shape' holds something other than non-negative integers");
      if (shape.size() == kMaxTensorRank) {
        return header_error(ErrorCode::LimitExceeded, name_, "rank above " + std::to_string(kMaxTensorRank));
      }
      shape.push_back(static_cast<size_t>(v));
      skip_spaces();
      if (eat(',')) {
        skip_spaces();
        continue;
      }
      if (peek() != ')') return bad("expected ',' or ')' in 'shape'");
    }
    return shape;
  }

  std::string_view s_;
  const std::string& name_;
  size_t pos_ = 0;
};

uint32_t read_le(const unsigned char* p, int bytes) {
  uint32_t v = 0;
  for (int i = bytes; i-- > 0;) v = (v << 8) | p[i];
  return v;
}

}  // namespace

const char* dtype_name(DType dtype) { return dtype == DType::Float32 ? "float32" : "float64"; }
size_t dtype_size(DType dtype) { return dtype == DType::Float32 ? 4 : 8; }

Result<NpyHeader> parse_npy_header(std::string_view bytes, const std::string& name, const NpyLimits& limits) {
  if (bytes.size() < kMagicSize || std::memcmp(bytes.data(), kMagic, kMagicSize) != 0) {
    return header_error(ErrorCode::BadMagic, name, "not a .npy file (missing the \\x93NUMPY magic)");
  }
  if (bytes.size() < 8) return header_error(ErrorCode::Truncated, name, "file ends inside the .npy preamble");
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
  NpyHeader header;
  header.major_version = u[6];
  const int minor = u[7];
  if (header.major_version < 1 || header.major_version > 3 || minor != 0) {
    return header_error(ErrorCode::UnsupportedVersion, name,
                        ".npy format version " + std::to_string(header.major_version) + "." + std::to_string(minor) +
                            " (1.0, 2.0 and 3.0 are read)");
  }
  const int len_bytes = header.major_version == 1 ? 2 : 4;
  const size_t prefix = 8 + static_cast<size_t>(len_bytes);
  if (bytes.size() < prefix) return header_error(ErrorCode::Truncated, name, "file ends inside the .npy preamble");
  const uint64_t header_len = read_le(u + 8, len_bytes);
  if (header_len > limits.max_header_bytes) {
    return header_error(ErrorCode::LimitExceeded, name,
                        "header of " + std::to_string(header_len) + " bytes exceeds the cap of " +
                            std::to_string(limits.max_header_bytes));
  }
  if (bytes.size() - prefix < header_len) return header_error(ErrorCode::Truncated, name, "file ends inside the .npy header");
  std::string_view text = bytes.substr(prefix, header_len);
  if (header.major_version < 3) {
    for (char c : text) {
      if (static_cast<unsigned char>(c) > 127) {
        return header_error(ErrorCode::InvalidData, name, "non-ASCII byte in a version 1/2 header");
      }
    }
  }
  header.data_offset = prefix + header_len;
  return HeaderDictParser(text, name).parse(std::move(header));
}

namespace {

template <typename T>
Result<AnyTensor> read_elements(std::ifstream& in, const NpyHeader& h, size_t count, const std::string& name) {
  std::vector<T> data(count);
  if (count != 0) {
    in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(count * sizeof(T)));
    if (!in) return header_error(ErrorCode::Io, name, "read failed in the element data");
  }
  return AnyTensor(Tensor<T>(h.shape, std::move(data)));
}

}  // namespace

namespace {

// An opened file whose header is valid and whose size matches the shape.
struct ValidatedNpy {
  std::ifstream in;
  NpyHeader header;
  size_t count = 0;  // elements
};

Result<ValidatedNpy> open_validated(const std::filesystem::path& path, const NpyLimits& limits) {
  const std::string name = path.string();
  std::error_code ec;
  const uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) return header_error(ErrorCode::Io, name, "cannot stat file: " + ec.message());
  ValidatedNpy v;
  v.in.open(path, std::ios::binary);
  if (!v.in) return header_error(ErrorCode::Io, name, "cannot open file for reading");
  // Read at most the preamble + the largest header allowed, then parse.
  std::string head(static_cast<size_t>(std::min<uint64_t>(file_size, 12 + limits.max_header_bytes)), '\0');
  v.in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (!v.in) return header_error(ErrorCode::Io, name, "read failed in the header");
  auto header = parse_npy_header(head, name, limits);
  if (!header) return header.error();
  v.header = header.value();
  const size_t item = dtype_size(v.header.dtype);
  // item is 4 or 8 (dtype_size), never 0.
  auto count = checked_element_count(v.header.shape, static_cast<size_t>(limits.max_data_bytes / item), name);
  if (!count) return count.error();
  v.count = *count;
  const uint64_t data_bytes = static_cast<uint64_t>(v.count) * item;
  const uint64_t have = file_size - v.header.data_offset;  // parse checked data_offset <= head.size() <= file_size
  if (have < data_bytes) {
    return header_error(ErrorCode::Truncated, name,
                        "shape " + shape_to_string(v.header.shape) + " needs " + std::to_string(data_bytes) +
                            " data bytes but the file holds " + std::to_string(have));
  }
  if (have > data_bytes) {
    return header_error(ErrorCode::InvalidData, name,
                        std::to_string(have - data_bytes) + " trailing bytes after the element data");
  }
  v.in.clear();
  v.in.seekg(static_cast<std::streamoff>(v.header.data_offset));
  return v;
}

}  // namespace

Result<AnyTensor> read_npy(const std::filesystem::path& path, const NpyLimits& limits) {
  auto v = open_validated(path, limits);
  if (!v) return v.error();
  if (v->header.dtype == DType::Float32) return read_elements<float>(v->in, v->header, v->count, path.string());
  return read_elements<double>(v->in, v->header, v->count, path.string());
}

struct NpySliceReader::File {
  ValidatedNpy npy;
};

NpySliceReader::NpySliceReader() = default;
NpySliceReader::~NpySliceReader() = default;
NpySliceReader::NpySliceReader(NpySliceReader&&) noexcept = default;
NpySliceReader& NpySliceReader::operator=(NpySliceReader&&) noexcept = default;

Result<NpySliceReader> NpySliceReader::open(const std::filesystem::path& path, const NpyLimits& limits) {
  auto v = open_validated(path, limits);
  if (!v) return v.error();
  if (v->header.dtype != DType::Float32)
    return make_error(ErrorCode::Unsupported, path.string() + ": holds float64, slices are read as float32 only");
  if (v->header.shape.empty())
    return make_error(ErrorCode::InvalidArgument, path.string() + ": a rank-0 array has no slices");
  NpySliceReader r;
  r.name_ = path.string();
  r.file_ = std::make_unique<File>(File{std::move(v.value())});
  const Shape& shape = r.file_->npy.header.shape;
  r.slices_ = shape[0];
  r.slice_elements_ = 1;
  for (size_t a = 1; a < shape.size(); ++a) r.slice_elements_ *= shape[a];  // bounded by checked_element_count
  return r;
}

const NpyHeader& NpySliceReader::header() const { return file_->npy.header; }

Status NpySliceReader::read(size_t first, size_t count, float* out) {
  if (first > slices_ || count > slices_ - first)
    return make_error(ErrorCode::OutOfBounds, name_ + ": slices " + std::to_string(first) + ".." +
                                                  std::to_string(first + count) + " of " + std::to_string(slices_));
  std::ifstream& in = file_->npy.in;
  const uint64_t offset = file_->npy.header.data_offset + static_cast<uint64_t>(first) * slice_elements_ * 4;
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(count * slice_elements_ * 4));
  if (!in) return make_error(ErrorCode::Io, name_ + ": read failed at slice " + std::to_string(first));
  if constexpr (std::endian::native != std::endian::little)
    static_assert(std::endian::native == std::endian::little, "the .npy data is little-endian");
  return ok_status();
}

template <typename T>
Result<Tensor<T>> read_npy_as(const std::filesystem::path& path, const NpyLimits& limits) {
  auto any = read_npy(path, limits);
  if (!any) return any.error();
  if (auto* t = std::get_if<Tensor<T>>(&*any)) return std::move(*t);
  const char* found = std::holds_alternative<Tensor<float>>(*any) ? "float32" : "float64";
  return make_error(ErrorCode::Unsupported, path.string() + ": holds " + found + " but " +
                                                (sizeof(T) == 4 ? "float32" : "float64") + " is required");
}

Result<std::string> encode_npy_header(DType dtype, const Shape& shape, int major_version) {
  if (major_version != 1 && major_version != 2) {
    return make_error(ErrorCode::InvalidArgument, "encode_npy_header: major version must be 1 or 2");
  }
  if (shape.size() > kMaxTensorRank) return make_error(ErrorCode::LimitExceeded, "encode_npy_header: rank above 8");
  std::string dict = std::string("{'descr': '") + (dtype == DType::Float32 ? "<f4" : "<f8") +
                     "', 'fortran_order': False, 'shape': " + shape_to_string(shape) + ", }";
  const size_t prefix = major_version == 1 ? 10 : 12;
  // Pad so that the data starts on a 64-byte boundary, as numpy does.
  size_t total = prefix + dict.size() + 1;
  size_t padded = (total + 63) / 64 * 64;
  dict.append(padded - total, ' ');
  dict.push_back('\n');
  const size_t hlen = dict.size();
  if (major_version == 1 && hlen > 0xFFFF) return make_error(ErrorCode::LimitExceeded, "encode_npy_header: header too long for 1.0");
  std::string out(kMagic, kMagicSize);
  out.push_back(static_cast<char>(major_version));
  out.push_back('\0');
  for (size_t i = 0; i < prefix - 8; ++i) out.push_back(static_cast<char>((hlen >> (8 * i)) & 0xFF));
  return out + dict;
}

template <typename T>
Status write_npy(const std::filesystem::path& path, const Tensor<T>& tensor, bool sync) {
  auto header = encode_npy_header(sizeof(T) == 4 ? DType::Float32 : DType::Float64, tensor.shape(), 1);
  if (!header) return header.error();
  AtomicFileWriter w(path);
  WTEX_TRY(w.open());
  WTEX_TRY(w.write(header->data(), header->size()));
  WTEX_TRY(w.write(tensor.data(), tensor.size() * sizeof(T)));
  return w.commit(sync);
}

Status write_npy(const std::filesystem::path& path, const AnyTensor& tensor) {
  return std::visit([&](const auto& t) { return write_npy(path, t); }, tensor);
}

template Result<Tensor<float>> read_npy_as<float>(const std::filesystem::path&, const NpyLimits&);
template Result<Tensor<double>> read_npy_as<double>(const std::filesystem::path&, const NpyLimits&);
template Status write_npy<float>(const std::filesystem::path&, const Tensor<float>&, bool);
template Status write_npy<double>(const std::filesystem::path&, const Tensor<double>&, bool);

}  // namespace wtex
