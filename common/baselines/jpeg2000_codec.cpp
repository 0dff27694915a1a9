#include "common/baselines/jpeg2000_codec.h"

#include <openjpeg.h>

#include <algorithm>
#include <cstring>
#include <memory>

namespace wtex::baselines {

namespace {

// OpenJPEG reports through callbacks; the last error becomes our message.
struct Messages {
  std::string error;
};
void on_error(const char* msg, void* data) {
  auto* m = static_cast<Messages*>(data);
  if (m->error.empty()) m->error = msg;
  while (!m->error.empty() && (m->error.back() == '\n' || m->error.back() == ' ')) m->error.pop_back();
}
void on_quiet(const char*, void*) {}

struct CodecFree {
  void operator()(opj_codec_t* c) const { opj_destroy_codec(c); }
};
struct StreamFree {
  void operator()(opj_stream_t* s) const { opj_stream_destroy(s); }
};
struct ImageFree {
  void operator()(opj_image_t* i) const { opj_image_destroy(i); }
};

// An output buffer with a cursor (OpenJPEG seeks back to patch markers).
struct Sink {
  std::vector<uint8_t> bytes;
  size_t pos = 0;
};
OPJ_SIZE_T sink_write(void* buf, OPJ_SIZE_T n, void* user) {
  auto* s = static_cast<Sink*>(user);
  if (s->pos + n > s->bytes.size()) s->bytes.resize(s->pos + n);
  std::memcpy(s->bytes.data() + s->pos, buf, n);
  s->pos += n;
  return n;
}
OPJ_OFF_T sink_skip(OPJ_OFF_T n, void* user) {
  auto* s = static_cast<Sink*>(user);
  if (n < 0 && static_cast<size_t>(-n) > s->pos) return -1;
  s->pos = static_cast<size_t>(static_cast<OPJ_OFF_T>(s->pos) + n);
  if (s->pos > s->bytes.size()) s->bytes.resize(s->pos, 0);
  return n;
}
OPJ_BOOL sink_seek(OPJ_OFF_T n, void* user) {
  auto* s = static_cast<Sink*>(user);
  if (n < 0) return OPJ_FALSE;
  s->pos = static_cast<size_t>(n);
  if (s->pos > s->bytes.size()) s->bytes.resize(s->pos, 0);
  return OPJ_TRUE;
}

struct Source {
  std::span<const uint8_t> bytes;
  size_t pos = 0;
};
OPJ_SIZE_T source_read(void* buf, OPJ_SIZE_T n, void* user) {
  auto* s = static_cast<Source*>(user);
  const size_t left = s->bytes.size() - s->pos;
  if (left == 0) return static_cast<OPJ_SIZE_T>(-1);  // OpenJPEG's end-of-stream marker
  const size_t k = std::min<size_t>(n, left);
  std::memcpy(buf, s->bytes.data() + s->pos, k);
  s->pos += k;
  return k;
}
OPJ_OFF_T source_skip(OPJ_OFF_T n, void* user) {
  auto* s = static_cast<Source*>(user);
  if (n < 0) {
    if (static_cast<size_t>(-n) > s->pos) return -1;
  } else if (static_cast<size_t>(n) > s->bytes.size() - s->pos) {
    n = static_cast<OPJ_OFF_T>(s->bytes.size() - s->pos);
  }
  s->pos = static_cast<size_t>(static_cast<OPJ_OFF_T>(s->pos) + n);
  return n;
}
OPJ_BOOL source_seek(OPJ_OFF_T n, void* user) {
  auto* s = static_cast<Source*>(user);
  if (n < 0 || static_cast<size_t>(n) > s->bytes.size()) return OPJ_FALSE;
  s->pos = static_cast<size_t>(n);
  return OPJ_TRUE;
}

void quiet_handlers(opj_codec_t* c, Messages& m) {
  opj_set_error_handler(c, on_error, &m);
  opj_set_warning_handler(c, on_quiet, nullptr);
  opj_set_info_handler(c, on_quiet, nullptr);
}

}  // namespace

Result<std::vector<uint8_t>> encode_j2k(const J2kImage& img, const J2kEncodeOptions& o) {
  const size_t plane = static_cast<size_t>(img.width) * img.height;
  if (img.width == 0 || img.height == 0 || img.samples.size() != 3 * plane || img.precision < 1 || img.precision > 16)
    return make_error(ErrorCode::InvalidArgument, "JPEG 2000 encode: expected 3 components of " +
                                                      std::to_string(img.width) + "x" + std::to_string(img.height) +
                                                      " samples of 1..16 bits");
  opj_image_cmptparm_t parms[3];
  std::memset(parms, 0, sizeof parms);
  for (auto& p : parms) {
    p.dx = p.dy = 1;
    p.w = img.width;
    p.h = img.height;
    p.prec = img.precision;
    p.sgnd = 0;
  }
  std::unique_ptr<opj_image_t, ImageFree> image(opj_image_create(3, parms, OPJ_CLRSPC_SRGB));
  if (!image) return make_error(ErrorCode::Unsupported, "JPEG 2000 encode: OpenJPEG cannot create the image");
  image->x0 = image->y0 = 0;
  image->x1 = img.width;
  image->y1 = img.height;
  for (int c = 0; c < 3; ++c)
    for (size_t i = 0; i < plane; ++i) image->comps[c].data[i] = img.samples[c * plane + i];

  opj_cparameters_t p;
  opj_set_default_encoder_parameters(&p);
  p.irreversible = 1;
  p.tcp_mct = 1;
  p.tcp_numlayers = 1;
  p.cp_disto_alloc = 1;
  // Rates are raw bytes (width·height·3·precision/8) over codestream bytes.
  const double raw = static_cast<double>(plane) * 3.0 * img.precision / 8.0;
  p.tcp_rates[0] = o.max_bytes > 0 ? static_cast<float>(std::max(1.0, raw / static_cast<double>(o.max_bytes))) : 1.0f;
  if (o.max_bytes > 0) p.max_cs_size = static_cast<int>(std::min<uint64_t>(o.max_bytes, 0x7fffffff));
  // 2^(resolutions − 1) must not exceed the smaller side.
  int res = 1;
  while (res < o.resolutions && (1u << res) <= std::min(img.width, img.height)) ++res;
  p.numresolution = res;

  Messages msg;
  std::unique_ptr<opj_codec_t, CodecFree> codec(opj_create_compress(OPJ_CODEC_J2K));
  if (!codec) return make_error(ErrorCode::Unsupported, "JPEG 2000 encode: OpenJPEG has no J2K encoder");
  quiet_handlers(codec.get(), msg);
  if (!opj_setup_encoder(codec.get(), &p, image.get()))
    return make_error(ErrorCode::Unsupported, "JPEG 2000 encode: OpenJPEG refused the parameters: " + msg.error);
  Sink sink;
  std::unique_ptr<opj_stream_t, StreamFree> stream(opj_stream_create(1 << 20, OPJ_FALSE));
  if (!stream) return make_error(ErrorCode::Unsupported, "JPEG 2000 encode: cannot create an OpenJPEG stream");
  opj_stream_set_user_data(stream.get(), &sink, nullptr);
  opj_stream_set_write_function(stream.get(), sink_write);
  opj_stream_set_skip_function(stream.get(), sink_skip);
  opj_stream_set_seek_function(stream.get(), sink_seek);
  if (!opj_start_compress(codec.get(), image.get(), stream.get()) || !opj_encode(codec.get(), stream.get()) ||
      !opj_end_compress(codec.get(), stream.get()))
    return make_error(ErrorCode::Unsupported, "JPEG 2000 encode: OpenJPEG failed: " + msg.error);
  stream.reset();  // flushes into the sink
  sink.bytes.resize(std::max(sink.bytes.size(), sink.pos));
  return std::move(sink.bytes);
}

Result<J2kImage> decode_j2k(std::span<const uint8_t> codestream, uint32_t width, uint32_t height, uint32_t precision,
                            const std::string& where) {
  Messages msg;
  std::unique_ptr<opj_codec_t, CodecFree> codec(opj_create_decompress(OPJ_CODEC_J2K));
  if (!codec) return make_error(ErrorCode::Unsupported, where + ": OpenJPEG has no J2K decoder");
  quiet_handlers(codec.get(), msg);
  opj_dparameters_t p;
  opj_set_default_decoder_parameters(&p);
  if (!opj_setup_decoder(codec.get(), &p)) return make_error(ErrorCode::Unsupported, where + ": " + msg.error);
  Source src{codestream, 0};
  std::unique_ptr<opj_stream_t, StreamFree> stream(opj_stream_create(1 << 16, OPJ_TRUE));
  if (!stream) return make_error(ErrorCode::Unsupported, where + ": cannot create an OpenJPEG stream");
  opj_stream_set_user_data(stream.get(), &src, nullptr);
  opj_stream_set_user_data_length(stream.get(), codestream.size());
  opj_stream_set_read_function(stream.get(), source_read);
  opj_stream_set_skip_function(stream.get(), source_skip);
  opj_stream_set_seek_function(stream.get(), source_seek);
  opj_image_t* raw = nullptr;
  if (!opj_read_header(stream.get(), codec.get(), &raw))
    return make_error(ErrorCode::InvalidData, where + ": not a JPEG 2000 codestream: " + msg.error);
  std::unique_ptr<opj_image_t, ImageFree> image(raw);
  if (image->numcomps != 3 || image->x1 - image->x0 != width || image->y1 - image->y0 != height)
    return make_error(ErrorCode::InvalidData, where + ": the codestream holds " + std::to_string(image->numcomps) +
                                                  " components of " + std::to_string(image->x1 - image->x0) + "x" +
                                                  std::to_string(image->y1 - image->y0) + ", not 3 of " +
                                                  std::to_string(width) + "x" + std::to_string(height));
  if (!opj_decode(codec.get(), stream.get(), image.get()) || !opj_end_decompress(codec.get(), stream.get()))
    return make_error(ErrorCode::InvalidData, where + ": JPEG 2000 decoding failed: " + msg.error);
  J2kImage out;
  out.width = width;
  out.height = height;
  out.precision = precision;
  const size_t plane = static_cast<size_t>(width) * height;
  out.samples.resize(3 * plane);
  const int32_t top = (1 << precision) - 1;
  for (int c = 0; c < 3; ++c) {
    const opj_image_comp_t& comp = image->comps[c];
    if (comp.w != width || comp.h != height || comp.prec != precision || comp.sgnd || !comp.data)
      return make_error(ErrorCode::InvalidData, where + ": component " + std::to_string(c) + " is not " +
                                                    std::to_string(width) + "x" + std::to_string(height) +
                                                    " unsigned samples of " + std::to_string(precision) + " bits");
    for (size_t i = 0; i < plane; ++i) out.samples[c * plane + i] = static_cast<uint16_t>(std::clamp(comp.data[i], 0, top));
  }
  return out;
}

}  // namespace wtex::baselines
