#include "common/image/png_io.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "common/core/atomic_file.h"
#include "common/image/srgb.h"

namespace wtex {

namespace fs = std::filesystem;

namespace {

// Largest PNG file read: above the compressed size of any image within
// kMaxImageDimension that a sane encoder produces.
constexpr uint64_t kMaxPngFileBytes = 1ull << 30;
// Deflate's best ratio is 1032:1, so a PNG's filtered image data (one filter
// byte + the packed row, per row) is at most this many bytes per file byte;
// a header declaring more belongs to a damaged file and is refused before
// libpng or we allocate the rows.
constexpr uint64_t kMaxDeflateRatio = 1032;

// libpng reports errors by longjmp. The functions that call setjmp below keep
// no C++ objects with destructors in their own frame (buffers live in the
// caller's frame and are passed by pointer), so the jump skips no destructor.
struct PngContext {
  char message[256] = {0};
  const uint8_t* data = nullptr;
  size_t size = 0;
  size_t offset = 0;
  std::string* out = nullptr;
};

void on_png_error(png_structp png, png_const_charp msg) {
  auto* ctx = static_cast<PngContext*>(png_get_error_ptr(png));
  std::snprintf(ctx->message, sizeof(ctx->message), "%s", msg ? msg : "libpng error");
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {
  // Warnings (e.g. an unknown ancillary chunk) do not affect the pixels.
}

void read_from_memory(png_structp png, png_bytep dst, png_size_t n) {
  auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
  if (n > ctx->size - ctx->offset) png_error(png, "file is truncated");
  std::memcpy(dst, ctx->data + ctx->offset, n);
  ctx->offset += n;
}

void write_to_string(png_structp png, png_bytep src, png_size_t n) {
  auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
  ctx->out->append(reinterpret_cast<const char*>(src), n);
}

void flush_nothing(png_structp) {}

struct DecodedPng {
  std::vector<uint8_t> pixels;  // big-endian samples for 16 bit
  std::vector<png_bytep> rows;
  png_uint_32 width = 0, height = 0;
  int channels = 0, bit_depth = 0;
  bool too_large = false;
  uint64_t raw_bytes = 0;     // filtered image data the header implies
  bool implausible = false;   // raw_bytes cannot come from a file this small
};

// Returns false with ctx->message set on a libpng error.
bool decode_png(PngContext* ctx, DecodedPng* out) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, ctx, on_png_error, on_png_warning);
  if (!png) {
    std::snprintf(ctx->message, sizeof(ctx->message), "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::snprintf(ctx->message, sizeof(ctx->message), "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, ctx, read_from_memory);
  // Enforce our own dimension cap inside libpng too, before it allocates.
  png_set_user_limits(png, kMaxImageDimension, kMaxImageDimension);
  png_read_info(png, info);
  {
    // Before expansion png_get_rowbytes is the packed row the file stores.
    const uint64_t packed = png_get_rowbytes(png, info);
    const uint64_t rows = png_get_image_height(png, info);
    out->raw_bytes = (packed + 1) * rows;  // both below 2^32 (user limits)
    if (out->raw_bytes / kMaxDeflateRatio > ctx->size) {
      out->implausible = true;
      png_destroy_read_struct(&png, &info, nullptr);
      return true;
    }
  }
  png_set_expand(png);  // palette -> RGB, gray < 8 bit -> 8 bit, tRNS -> alpha
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out->width = png_get_image_width(png, info);
  out->height = png_get_image_height(png, info);
  out->channels = png_get_channels(png, info);
  out->bit_depth = png_get_bit_depth(png, info);
  if (out->width == 0 || out->height == 0 || out->width > kMaxImageDimension ||
      out->height > kMaxImageDimension ||
      static_cast<uint64_t>(out->width) * out->height > kMaxImagePixels) {
    out->too_large = true;
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
  }
  const size_t rowbytes = png_get_rowbytes(png, info);
  out->pixels.resize(rowbytes * out->height);
  out->rows.resize(out->height);
  for (png_uint_32 y = 0; y < out->height; ++y) out->rows[y] = out->pixels.data() + rowbytes * y;
  png_read_image(png, out->rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

struct EncodeRequest {
  const std::vector<png_bytep>* rows = nullptr;
  png_uint_32 width = 0, height = 0;
  int color_type = 0, bit_depth = 0;
  bool srgb = false;
};

bool run_png_encoder(PngContext* ctx, const EncodeRequest* req) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, ctx, on_png_error, on_png_warning);
  if (!png) {
    std::snprintf(ctx->message, sizeof(ctx->message), "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(ctx->message, sizeof(ctx->message), "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, ctx, write_to_string, flush_nothing);
  png_set_IHDR(png, info, req->width, req->height, req->bit_depth, req->color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Tag the encoding so that viewers show the file correctly; our reader
  // uses the transfer function declared by the caller instead.
  if (req->srgb)
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  else
    png_set_gAMA(png, info, 1.0);
  png_write_info(png, info);
  png_write_image(png, const_cast<png_bytepp>(req->rows->data()));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

const char* transfer_function_name(TransferFunction tf) {
  return tf == TransferFunction::Srgb ? "srgb" : "linear";
}

Result<TransferFunction> parse_transfer_function(const std::string& name) {
  if (name == "srgb") return TransferFunction::Srgb;
  if (name == "linear") return TransferFunction::Linear;
  return make_error(ErrorCode::InvalidArgument,
                    "unknown transfer function '" + name + "' (expected 'srgb' or 'linear')");
}

Result<ImageF> read_png_memory(const uint8_t* bytes, size_t size, TransferFunction tf,
                               const std::string& name, PngInfo* info) {
  if (size < 8 || png_sig_cmp(bytes, 0, 8) != 0)
    return make_error(ErrorCode::BadMagic, name + ": not a PNG file");
  PngContext ctx;
  ctx.data = bytes;
  ctx.size = size;
  DecodedPng raw;
  if (!decode_png(&ctx, &raw))
    return make_error(ErrorCode::InvalidData, name + ": libpng: " + ctx.message);
  if (raw.implausible)
    return make_error(ErrorCode::Truncated,
                      name + ": " + std::to_string(size) + " bytes cannot hold the " +
                          std::to_string(raw.raw_bytes) +
                          " bytes of image data the header declares (deflate packs at most " +
                          std::to_string(kMaxDeflateRatio) + " bytes into one)");
  if (raw.too_large)
    return make_error(ErrorCode::LimitExceeded,
                      name + ": image size " + std::to_string(raw.width) + "x" +
                          std::to_string(raw.height) + " is empty or exceeds the limit of " +
                          std::to_string(kMaxImageDimension) + " per side and " +
                          std::to_string(kMaxImagePixels) + " pixels");
  const int w = static_cast<int>(raw.width), h = static_cast<int>(raw.height);
  WTEX_TRY(check_image_shape(w, h, raw.channels, name));
  if (raw.bit_depth != 8 && raw.bit_depth != 16)
    return make_error(ErrorCode::Unsupported,
                      name + ": bit depth " + std::to_string(raw.bit_depth) + " after expansion");

  // Decode every possible code once: 256 or 65536 entries per curve.
  const int max_code = raw.bit_depth == 16 ? 65535 : 255;
  std::vector<float> colour_lut(static_cast<size_t>(max_code) + 1);
  std::vector<float> alpha_lut(static_cast<size_t>(max_code) + 1);
  for (int code = 0; code <= max_code; ++code) {
    const float v = static_cast<float>(static_cast<double>(code) / max_code);  // max_code > 0
    alpha_lut[static_cast<size_t>(code)] = v;
    colour_lut[static_cast<size_t>(code)] = tf == TransferFunction::Srgb ? srgb_to_linear(v) : v;
  }
  // Gray+alpha and RGBA carry alpha last.
  const bool has_alpha = raw.channels == 2 || raw.channels == 4;
  ImageF image(w, h, raw.channels);
  for (int y = 0; y < h; ++y) {
    const uint8_t* row = raw.rows[static_cast<size_t>(y)];
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < raw.channels; ++c) {
        const size_t s = static_cast<size_t>(x) * static_cast<size_t>(raw.channels) +
                         static_cast<size_t>(c);
        const int code = raw.bit_depth == 16 ? (row[2 * s] << 8) | row[2 * s + 1] : row[s];
        const bool alpha = has_alpha && c == raw.channels - 1;
        image.at(x, y, c) = (alpha ? alpha_lut : colour_lut)[static_cast<size_t>(code)];
      }
    }
  }
  if (info) *info = PngInfo{w, h, raw.channels, raw.bit_depth};
  return image;
}

Result<ImageF> read_png(const fs::path& path, TransferFunction tf, PngInfo* info) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    return make_error(ErrorCode::NotFound, path.string() + ": no such file");
  auto bytes = read_file(path, kMaxPngFileBytes);
  if (!bytes) return bytes.error();
  return read_png_memory(reinterpret_cast<const uint8_t*>(bytes->data()), bytes->size(), tf,
                         path.string(), info);
}

Result<std::string> encode_png(const ImageF& image, int bit_depth, TransferFunction tf,
                               const std::string& name) {
  WTEX_TRY(check_image_shape(image.width, image.height, image.channels, name));
  if (bit_depth != 8 && bit_depth != 16)
    return make_error(ErrorCode::InvalidArgument,
                      name + ": PNG bit depth must be 8 or 16, not " + std::to_string(bit_depth));
  if (image.data.size() != image.pixel_count() * static_cast<size_t>(image.channels))
    return make_error(ErrorCode::InvalidArgument,
                      name + ": image buffer size does not match its width*height*channels");
  for (size_t i = 0; i < image.data.size(); ++i)
    if (std::isnan(image.data[i]))
      return make_error(ErrorCode::InvalidData,
                        name + ": NaN at sample " + std::to_string(i) + " cannot be encoded");

  const int max_code = bit_depth == 16 ? 65535 : 255;
  const bool has_alpha = image.channels == 2 || image.channels == 4;
  const size_t bytes_per_sample = bit_depth == 16 ? 2 : 1;
  const size_t rowbytes = static_cast<size_t>(image.width) * static_cast<size_t>(image.channels) *
                          bytes_per_sample;
  std::vector<uint8_t> pixels(rowbytes * static_cast<size_t>(image.height));
  std::vector<png_bytep> rows(static_cast<size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    uint8_t* row = pixels.data() + rowbytes * static_cast<size_t>(y);
    rows[static_cast<size_t>(y)] = row;
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < image.channels; ++c) {
        // Clamp: codes cannot hold values outside [0, 1] (+Inf saturates).
        float v = std::clamp(image.at(x, y, c), 0.0f, 1.0f);
        const bool alpha = has_alpha && c == image.channels - 1;
        if (!alpha && tf == TransferFunction::Srgb) v = linear_to_srgb(v);
        const int code = static_cast<int>(std::lround(static_cast<double>(v) * max_code));
        const size_t s = static_cast<size_t>(x) * static_cast<size_t>(image.channels) +
                         static_cast<size_t>(c);
        if (bit_depth == 16) {
          row[2 * s] = static_cast<uint8_t>(code >> 8);
          row[2 * s + 1] = static_cast<uint8_t>(code & 0xff);
        } else {
          row[s] = static_cast<uint8_t>(code);
        }
      }
    }
  }
  static const int kColorTypes[4] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                     PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
  EncodeRequest req;
  req.rows = &rows;
  req.width = static_cast<png_uint_32>(image.width);
  req.height = static_cast<png_uint_32>(image.height);
  req.color_type = kColorTypes[image.channels - 1];
  req.bit_depth = bit_depth;
  req.srgb = tf == TransferFunction::Srgb;
  std::string encoded;
  PngContext ctx;
  ctx.out = &encoded;
  if (!run_png_encoder(&ctx, &req))
    return make_error(ErrorCode::Io, name + ": libpng: " + ctx.message);
  return encoded;
}

Status write_png(const ImageF& image, const fs::path& path, int bit_depth, TransferFunction tf) {
  auto encoded = encode_png(image, bit_depth, tf, path.string());
  if (!encoded) return encoded.error();
  return write_file_atomic(path, *encoded);
}

}  // namespace wtex
