// --list output (see v4l2_list.h).
#include "capture/v4l2_list.h"

#include <fcntl.h>

#include <cerrno>
#include <cstring>

#include "capture/frame_format.h"
#include "capture/v4l2_query.h"
#include "capture/v4l2_source.h"

namespace wtex::capture {

namespace {

double seconds(uint32_t num, uint32_t den) { return den ? static_cast<double>(num) / den : 0.0; }  // den 0: unknown
double fps(uint32_t num, uint32_t den) { return num ? static_cast<double>(den) / num : 0.0; }      // num 0: unknown

void list_one(std::FILE* out, const std::string& path, V4l2Syscalls& sys) {
  const int fd = sys.open(path.c_str(), O_RDWR | O_NONBLOCK);
  if (fd < 0) {
    std::fprintf(out, "%s: cannot open: %s\n\n", path.c_str(), std::strerror(errno));
    return;
  }
  auto id = query_identity(sys, fd, path);
  if (!id) {
    std::fprintf(out, "%s\n\n", id.error().message().c_str());
    sys.close(fd);
    return;
  }
  std::fprintf(out, "%s: %s (driver %s, bus %s)\n", path.c_str(), id->card.c_str(), id->driver.c_str(),
               id->bus_info.c_str());
  std::fprintf(out, "\tCapabilities: %s\n", capability_names(id->capabilities).c_str());
  if (!is_streaming_capture(*id)) {
    std::fprintf(out, "\t(not a video capture node with streaming I/O; not usable for capture)\n\n");
    sys.close(fd);
    return;
  }
  std::fprintf(out, "\tioctl: VIDIOC_ENUM_FMT\n\tType: Video Capture\n\n");
  const auto formats = enumerate_formats(sys, fd, true);
  for (size_t i = 0; i < formats.size(); ++i) {
    const FormatDescription& f = formats[i];
    std::fprintf(out, "\t[%zu]: '%s' (%s%s%s)%s\n", i, fourcc_string(f.fourcc).c_str(), f.description.c_str(),
                 f.compressed ? ", compressed" : "", f.emulated ? ", emulated" : "",
                 is_supported_fourcc(f.fourcc) ? "" : "  [not supported by wtex-capture]");
    for (const FrameSize& s : f.sizes) {
      if (!s.discrete) {
        std::fprintf(out, "\t\tSize: Stepwise %ux%u - %ux%u with step %u/%u\n", s.min_w, s.min_h, s.max_w, s.max_h,
                     s.step_w, s.step_h);
        continue;
      }
      std::fprintf(out, "\t\tSize: Discrete %ux%u\n", s.width, s.height);
      for (const FrameInterval& iv : s.intervals) {
        if (iv.discrete)
          std::fprintf(out, "\t\t\tInterval: Discrete %.3fs (%.3f fps)\n", seconds(iv.num, iv.den), fps(iv.num, iv.den));
        else
          std::fprintf(out, "\t\t\tInterval: Stepwise %.3fs - %.3fs with step %.3fs (%.3f-%.3f fps)\n",
                       seconds(iv.min_num, iv.min_den), seconds(iv.max_num, iv.max_den),
                       seconds(iv.step_num, iv.step_den), fps(iv.max_num, iv.max_den), fps(iv.min_num, iv.min_den));
      }
    }
  }
  std::fprintf(out, "\n");
  sys.close(fd);
}

}  // namespace

Status list_devices(std::FILE* out, const std::string& device, V4l2Syscalls& sys) {
  if (!device.empty()) {
    const int fd = sys.open(device.c_str(), O_RDWR | O_NONBLOCK);
    if (fd < 0 && (errno == ENOENT || errno == ENODEV))
      return make_error(ErrorCode::NotFound, device + ": no such video device");
    if (fd >= 0) sys.close(fd);
    list_one(out, device, sys);
    return ok_status();
  }
  const auto nodes = list_video_nodes();
  if (nodes.empty())
    return make_error(ErrorCode::NotFound,
                      "no V4L2 devices: /dev/video* does not exist on this machine (is a camera plugged in and its "
                      "driver loaded?)");
  for (const std::string& n : nodes) list_one(out, n, sys);
  return ok_status();
}

}  // namespace wtex::capture
