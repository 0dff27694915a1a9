// FrameFormat names, JSON form and sanity checks.
#include "capture/frame_format.h"

#include <linux/videodev2.h>

#include <array>
#include <cctype>
#include <utility>

#include "common/image/image.h"

namespace wtex::capture {

namespace {

using NameTable = std::initializer_list<std::pair<uint32_t, const char*>>;

const NameTable kColorspaces = {
    {V4L2_COLORSPACE_DEFAULT, "default"},       {V4L2_COLORSPACE_SMPTE170M, "smpte170m"},
    {V4L2_COLORSPACE_SMPTE240M, "smpte240m"},   {V4L2_COLORSPACE_REC709, "rec709"},
    {V4L2_COLORSPACE_BT878, "bt878"},           {V4L2_COLORSPACE_470_SYSTEM_M, "470m"},
    {V4L2_COLORSPACE_470_SYSTEM_BG, "470bg"},   {V4L2_COLORSPACE_JPEG, "jpeg"},
    {V4L2_COLORSPACE_SRGB, "srgb"},             {V4L2_COLORSPACE_OPRGB, "oprgb"},
    {V4L2_COLORSPACE_BT2020, "bt2020"},         {V4L2_COLORSPACE_RAW, "raw"},
    {V4L2_COLORSPACE_DCI_P3, "dci-p3"}};
const NameTable kYcbcrEncs = {{V4L2_YCBCR_ENC_DEFAULT, "default"},     {V4L2_YCBCR_ENC_601, "601"},
                              {V4L2_YCBCR_ENC_709, "709"},             {V4L2_YCBCR_ENC_XV601, "xv601"},
                              {V4L2_YCBCR_ENC_XV709, "xv709"},         {V4L2_YCBCR_ENC_SYCC, "sycc"},
                              {V4L2_YCBCR_ENC_BT2020, "bt2020"},       {V4L2_YCBCR_ENC_BT2020_CONST_LUM, "bt2020c"},
                              {V4L2_YCBCR_ENC_SMPTE240M, "smpte240m"}};
const NameTable kQuantizations = {{V4L2_QUANTIZATION_DEFAULT, "default"},
                                  {V4L2_QUANTIZATION_FULL_RANGE, "full-range"},
                                  {V4L2_QUANTIZATION_LIM_RANGE, "lim-range"}};
const NameTable kXferFuncs = {{V4L2_XFER_FUNC_DEFAULT, "default"}, {V4L2_XFER_FUNC_709, "709"},
                              {V4L2_XFER_FUNC_SRGB, "srgb"},       {V4L2_XFER_FUNC_OPRGB, "oprgb"},
                              {V4L2_XFER_FUNC_SMPTE240M, "smpte240m"}, {V4L2_XFER_FUNC_NONE, "none"},
                              {V4L2_XFER_FUNC_DCI_P3, "dci-p3"},   {V4L2_XFER_FUNC_SMPTE2084, "smpte2084"}};

std::string name_of(const NameTable& table, uint32_t v) {
  for (const auto& [value, name] : table)
    if (value == v) return name;
  return "unknown(" + std::to_string(v) + ")";
}

Result<uint32_t> value_of(const NameTable& table, const std::string& s, const char* kind) {
  for (const auto& [value, name] : table)
    if (s == name) return value;
  std::string known;
  for (const auto& [value, name] : table) known += (known.empty() ? "" : ", ") + std::string(name);
  return make_error(ErrorCode::InvalidArgument, "unknown " + std::string(kind) + " '" + s + "' (known: " + known + ")");
}

}  // namespace

std::string fourcc_string(uint32_t fourcc) {
  std::string s(4, ' ');
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((fourcc >> (8 * i)) & 0xff);
    s[static_cast<size_t>(i)] = std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  }
  return s;
}

Result<uint32_t> fourcc_from_string(const std::string& four) {
  if (four.size() != 4)
    return make_error(ErrorCode::InvalidArgument, "pixel format '" + four + "' is not four characters");
  return v4l2_fourcc(four[0], four[1], four[2], four[3]);
}

Result<uint32_t> parse_capture_fourcc(const std::string& name) {
  std::string s;
  for (char c : name) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "yuyv") return static_cast<uint32_t>(V4L2_PIX_FMT_YUYV);
  if (s == "mjpeg" || s == "mjpg") return static_cast<uint32_t>(V4L2_PIX_FMT_MJPEG);
  return make_error(ErrorCode::InvalidArgument,
                    "--format '" + name + "': only yuyv and mjpeg are converted radiometrically");
}

bool is_supported_fourcc(uint32_t fourcc) { return fourcc == V4L2_PIX_FMT_YUYV || fourcc == V4L2_PIX_FMT_MJPEG; }

std::string colorspace_name(uint32_t v) { return name_of(kColorspaces, v); }
std::string ycbcr_enc_name(uint32_t v) { return name_of(kYcbcrEncs, v); }
std::string quantization_name(uint32_t v) { return name_of(kQuantizations, v); }
std::string xfer_func_name(uint32_t v) { return name_of(kXferFuncs, v); }
Result<uint32_t> colorspace_from_name(const std::string& s) { return value_of(kColorspaces, s, "colorspace"); }
Result<uint32_t> ycbcr_enc_from_name(const std::string& s) { return value_of(kYcbcrEncs, s, "ycbcr_enc"); }
Result<uint32_t> quantization_from_name(const std::string& s) { return value_of(kQuantizations, s, "quantization"); }
Result<uint32_t> xfer_func_from_name(const std::string& s) { return value_of(kXferFuncs, s, "xfer_func"); }

nlohmann::json format_to_json(const FrameFormat& f) {
  return {{"fourcc", fourcc_string(f.fourcc)},
          {"width", f.width},
          {"height", f.height},
          {"bytesperline", f.bytesperline},
          {"sizeimage", f.sizeimage},
          {"colorspace", colorspace_name(f.colorspace)},
          {"ycbcr_enc", ycbcr_enc_name(f.ycbcr_enc)},
          {"quantization", quantization_name(f.quantization)},
          {"xfer_func", xfer_func_name(f.xfer_func)}};
}

Result<FrameFormat> format_from_json(const nlohmann::json& j, const std::string& what) {
  auto bad = [&](const std::string& field, const std::string& problem) {
    return make_error(ErrorCode::InvalidData, what + ": format." + field + ": " + problem);
  };
  if (!j.is_object()) return make_error(ErrorCode::InvalidData, what + ": format: expected an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    static const std::array<const char*, 9> known = {"fourcc",    "width",     "height",       "bytesperline", "sizeimage",
                                                     "colorspace", "ycbcr_enc", "quantization", "xfer_func"};
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) return bad(it.key(), "unknown field");
  }
  FrameFormat f;
  if (!j.contains("fourcc") || !j["fourcc"].is_string()) return bad("fourcc", "required four-character string");
  auto fourcc = fourcc_from_string(j["fourcc"].get<std::string>());
  if (!fourcc) return bad("fourcc", fourcc.error().detail());
  f.fourcc = *fourcc;
  auto integer = [&](const char* key, bool required, int64_t lo, int64_t hi, int64_t* out) -> Status {
    if (!j.contains(key)) {
      if (required) return bad(key, "required integer");
      return ok_status();
    }
    if (!j[key].is_number_integer()) return bad(key, "expected an integer");
    const int64_t v = j[key].get<int64_t>();
    if (v < lo || v > hi) return bad(key, std::to_string(v) + " is out of range");
    *out = v;
    return ok_status();
  };
  int64_t w = 0, h = 0, bpl = 0, size = 0;
  WTEX_TRY(integer("width", true, 1, kMaxImageDimension, &w));
  WTEX_TRY(integer("height", true, 1, kMaxImageDimension, &h));
  WTEX_TRY(integer("bytesperline", false, 0, 1 << 20, &bpl));
  WTEX_TRY(integer("sizeimage", true, 1, int64_t{1} << 30, &size));
  f.width = static_cast<int>(w);
  f.height = static_cast<int>(h);
  f.bytesperline = static_cast<uint32_t>(bpl);
  f.sizeimage = static_cast<uint32_t>(size);
  auto named = [&](const char* key, Result<uint32_t> (*parse)(const std::string&), uint32_t* out) -> Status {
    if (!j.contains(key)) return ok_status();  // DEFAULT
    if (!j[key].is_string()) return bad(key, "expected a string");
    auto v = parse(j[key].get<std::string>());
    if (!v) return bad(key, v.error().detail());
    *out = *v;
    return ok_status();
  };
  WTEX_TRY(named("colorspace", colorspace_from_name, &f.colorspace));
  WTEX_TRY(named("ycbcr_enc", ycbcr_enc_from_name, &f.ycbcr_enc));
  WTEX_TRY(named("quantization", quantization_from_name, &f.quantization));
  WTEX_TRY(named("xfer_func", xfer_func_from_name, &f.xfer_func));
  return f;
}

Status check_frame_format(const FrameFormat& f, const std::string& what) {
  if (!is_supported_fourcc(f.fourcc))
    return make_error(ErrorCode::Unsupported, what + ": pixel format '" + fourcc_string(f.fourcc) +
                                                  "' is not supported (only YUYV and MJPG are converted; "
                                                  "radiometry needs the unmodified pixels)");
  WTEX_TRY(check_image_shape(f.width, f.height, 3, what));
  if (f.fourcc == V4L2_PIX_FMT_YUYV) {
    // Two pixels share four bytes (Y0 Cb Y1 Cr); an odd width still needs a whole pair.
    const uint64_t min_row = (static_cast<uint64_t>(f.width) + 1) / 2 * 4;
    if (f.bytesperline < min_row)
      return make_error(ErrorCode::InvalidData, what + ": YUYV bytesperline " + std::to_string(f.bytesperline) +
                                                    " is below the " + std::to_string(min_row) + " bytes a " +
                                                    std::to_string(f.width) + "-pixel row needs");
    const uint64_t min_size = static_cast<uint64_t>(f.bytesperline) * (static_cast<uint64_t>(f.height) - 1) + min_row;
    if (f.sizeimage < min_size)
      return make_error(ErrorCode::InvalidData, what + ": YUYV sizeimage " + std::to_string(f.sizeimage) +
                                                    " is below the " + std::to_string(min_size) +
                                                    " bytes that bytesperline x height needs");
  } else if (f.sizeimage == 0) {
    return make_error(ErrorCode::InvalidData, what + ": MJPG sizeimage is 0");
  }
  return ok_status();
}

}  // namespace wtex::capture
