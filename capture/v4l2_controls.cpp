// Radiometric controls on a V4L2 device: automatic exposure, gain and white
// balance off, fixed exposure time and gain, and a read-back of every value
// so the session records what the driver really holds (drivers round to
// their step and clamp silently).
#include <linux/videodev2.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "capture/v4l2_source.h"

namespace wtex::capture {

namespace {

struct ControlInfo {
  bool present = false;
  v4l2_queryctrl q{};
};

ControlInfo query_control(V4l2Syscalls& sys, int fd, uint32_t id) {
  ControlInfo info;
  info.q.id = id;
  if (xioctl(sys, fd, VIDIOC_QUERYCTRL, &info.q) == 0 && !(info.q.flags & V4L2_CTRL_FLAG_DISABLED)) info.present = true;
  return info;
}

Result<int64_t> get_control(V4l2Syscalls& sys, int fd, uint32_t id, const std::string& what) {
  v4l2_control c{};
  c.id = id;
  if (xioctl(sys, fd, VIDIOC_G_CTRL, &c) < 0) return make_error(ErrorCode::Io, errno_message(what, "VIDIOC_G_CTRL", errno));
  return static_cast<int64_t>(c.value);
}

// Sets a control (refusing values outside its range, which drivers would
// clamp silently) and returns the value read back.
Result<int64_t> set_control(V4l2Syscalls& sys, int fd, const ControlInfo& info, int64_t value, const std::string& what) {
  const std::string name = reinterpret_cast<const char*>(info.q.name);
  if (value < info.q.minimum || value > info.q.maximum)
    return make_error(ErrorCode::InvalidArgument, what + ": " + name + " " + std::to_string(value) +
                                                      " is outside the driver's range " +
                                                      std::to_string(info.q.minimum) + ".." +
                                                      std::to_string(info.q.maximum));
  v4l2_control c{};
  c.id = info.q.id;
  c.value = static_cast<int32_t>(value);
  if (xioctl(sys, fd, VIDIOC_S_CTRL, &c) < 0) {
    const int err = errno;
    if (err == EBUSY) return make_error(ErrorCode::Io, what + ": " + name + " is busy (EBUSY): another program holds the camera");
    return make_error(ErrorCode::Io, errno_message(what + ": " + name, "VIDIOC_S_CTRL", err));
  }
  return get_control(sys, fd, info.q.id, what);
}

}  // namespace

Result<AppliedControls> V4l2Source::apply_controls(const ControlRequest& request) {
  AppliedControls out;
  auto record = [&](const char* name, uint32_t id, std::optional<int64_t> requested, int64_t applied, const char* unit) {
    out.controls.push_back({name, id, requested, applied, unit});
    if (requested && *requested != applied)
      out.warnings.push_back(std::string(name) + ": asked for " + std::to_string(*requested) + ", the driver holds " +
                             std::to_string(applied));
  };
  // Automatic modes first: while auto exposure is on, the absolute exposure
  // control is inactive and writes to it are ignored or refused.
  if (request.manual_exposure) {
    const ControlInfo ae = query_control(sys_, fd_, V4L2_CID_EXPOSURE_AUTO);
    if (ae.present) {
      auto v = set_control(sys_, fd_, ae, V4L2_EXPOSURE_MANUAL, path_);
      if (!v) return v.error();
      record("exposure_auto", V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_MANUAL, *v, "menu (1 = manual)");
    } else if (request.exposure_us) {
      return make_error(ErrorCode::Unsupported, path_ + ": the camera has no auto-exposure control to switch off");
    }
    // Otherwise UVC cameras may lower the frame rate to lengthen exposure.
    const ControlInfo prio = query_control(sys_, fd_, V4L2_CID_EXPOSURE_AUTO_PRIORITY);
    if (prio.present) {
      auto v = set_control(sys_, fd_, prio, 0, path_);
      if (!v) return v.error();
      record("exposure_dynamic_framerate", V4L2_CID_EXPOSURE_AUTO_PRIORITY, 0, *v, "bool");
    }
    const ControlInfo ag = query_control(sys_, fd_, V4L2_CID_AUTOGAIN);
    if (ag.present) {
      auto v = set_control(sys_, fd_, ag, 0, path_);
      if (!v) return v.error();
      record("gain_automatic", V4L2_CID_AUTOGAIN, 0, *v, "bool");
    }
    const ControlInfo awb = query_control(sys_, fd_, V4L2_CID_AUTO_WHITE_BALANCE);
    if (awb.present) {
      auto v = set_control(sys_, fd_, awb, 0, path_);
      if (!v) return v.error();
      record("white_balance_automatic", V4L2_CID_AUTO_WHITE_BALANCE, 0, *v, "bool");
    }
  }
  const ControlInfo exp = query_control(sys_, fd_, V4L2_CID_EXPOSURE_ABSOLUTE);
  if (request.exposure_us) {
    if (!exp.present)
      return make_error(ErrorCode::Unsupported,
                        path_ + ": the camera has no exposure_time_absolute control, so --exposure-us cannot be applied");
    // The control counts 100 us steps (V4L2 spec); at least one step.
    const int64_t units = std::max<int64_t>(1, std::llround(static_cast<double>(*request.exposure_us) / 100.0));
    auto v = set_control(sys_, fd_, exp, units, path_);
    if (!v) return v.error();
    record("exposure_time_absolute", V4L2_CID_EXPOSURE_ABSOLUTE, units, *v, "100 us");
    out.exposure_seconds = static_cast<double>(*v) * 100e-6;
  } else if (exp.present) {
    auto v = get_control(sys_, fd_, V4L2_CID_EXPOSURE_ABSOLUTE, path_);
    if (!v) return v.error();
    record("exposure_time_absolute", V4L2_CID_EXPOSURE_ABSOLUTE, std::nullopt, *v, "100 us");
    if (*v > 0) out.exposure_seconds = static_cast<double>(*v) * 100e-6;
  }
  const ControlInfo gain = query_control(sys_, fd_, V4L2_CID_GAIN);
  if (request.gain) {
    if (!gain.present) return make_error(ErrorCode::Unsupported, path_ + ": the camera has no gain control (--gain)");
    auto v = set_control(sys_, fd_, gain, *request.gain, path_);
    if (!v) return v.error();
    record("gain", V4L2_CID_GAIN, *request.gain, *v, "driver units");
  } else if (gain.present) {
    auto v = get_control(sys_, fd_, V4L2_CID_GAIN, path_);
    if (!v) return v.error();
    record("gain", V4L2_CID_GAIN, std::nullopt, *v, "driver units");
  }
  const ControlInfo wb = query_control(sys_, fd_, V4L2_CID_WHITE_BALANCE_TEMPERATURE);
  if (wb.present) {
    auto v = get_control(sys_, fd_, V4L2_CID_WHITE_BALANCE_TEMPERATURE, path_);
    if (!v) return v.error();
    record("white_balance_temperature", V4L2_CID_WHITE_BALANCE_TEMPERATURE, std::nullopt, *v, "K");
  }
  return out;
}

}  // namespace wtex::capture
