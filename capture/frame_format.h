// FrameFormat: what a frame source delivers, exactly as V4L2 describes it
// (pixel format, size, the driver's row stride and buffer size, and its
// colour-encoding fields). Raw buffers plus this struct are everything the
// conversion path needs, so a recorded frame replays bit for bit.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "common/core/result.h"

namespace wtex::capture {

struct FrameFormat {
  uint32_t fourcc = 0;        // V4L2_PIX_FMT_YUYV or V4L2_PIX_FMT_MJPEG
  int width = 0;
  int height = 0;
  uint32_t bytesperline = 0;  // row stride in bytes (YUYV); 0 for compressed formats
  uint32_t sizeimage = 0;     // largest number of bytes one frame may hold
  // enum v4l2_colorspace / v4l2_ycbcr_encoding / v4l2_quantization /
  // v4l2_xfer_func, as the driver reported them (0 = DEFAULT).
  uint32_t colorspace = 0;
  uint32_t ycbcr_enc = 0;
  uint32_t quantization = 0;
  uint32_t xfer_func = 0;
};

// "YUYV", "MJPG": the four characters of a V4L2 pixel format code.
std::string fourcc_string(uint32_t fourcc);
// Accepts "yuyv" / "YUYV" and "mjpeg" / "mjpg" / "MJPG" (the formats this tool
// converts). InvalidArgument for anything else.
Result<uint32_t> parse_capture_fourcc(const std::string& name);
// Any four printable characters -> the code (used by recordings, which may
// name formats this tool cannot convert; those fail later as Unsupported).
Result<uint32_t> fourcc_from_string(const std::string& four);
bool is_supported_fourcc(uint32_t fourcc);

// Names of the V4L2 colour-encoding enums ("srgb", "601", "lim-range", ...),
// and back. Unknown numbers print as "unknown(N)".
std::string colorspace_name(uint32_t v);
std::string ycbcr_enc_name(uint32_t v);
std::string quantization_name(uint32_t v);
std::string xfer_func_name(uint32_t v);
Result<uint32_t> colorspace_from_name(const std::string& s);
Result<uint32_t> ycbcr_enc_from_name(const std::string& s);
Result<uint32_t> quantization_from_name(const std::string& s);
Result<uint32_t> xfer_func_from_name(const std::string& s);

// JSON form used in recordings and in session.json's calibration record;
// `what` names the file in errors.
nlohmann::json format_to_json(const FrameFormat& f);
Result<FrameFormat> format_from_json(const nlohmann::json& j, const std::string& what);

// Checks that the driver's numbers are usable before any buffer is read:
// supported fourcc, size 1..16384, and for YUYV bytesperline >= 2 bytes per
// pixel (rounded up to whole pixel pairs) and sizeimage >= bytesperline*height.
Status check_frame_format(const FrameFormat& f, const std::string& what);

}  // namespace wtex::capture
