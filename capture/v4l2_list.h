// --list: every V4L2 node with its identity, capture formats, frame sizes and
// frame intervals, in the layout of `v4l2-ctl --list-formats-ext`.
#pragma once

#include <cstdio>
#include <string>

#include "capture/v4l2_syscalls.h"
#include "common/core/result.h"

namespace wtex::capture {

// Lists `device`, or all /dev/video* when it is empty. NotFound when there
// is no node at all (the message says so); a node that cannot be opened is
// listed with its error.
Status list_devices(std::FILE* out, const std::string& device, V4l2Syscalls& sys = real_v4l2_syscalls());

}  // namespace wtex::capture
