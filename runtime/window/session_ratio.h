// The raw bytes of a container's compression ratio as wtex-encode and
// wtex-eval define it: the session's valid texel samples × 3 (one byte per
// channel), over the file less its mesh section (ContainerFacts). The
// container does not record that count, so the window re-samples the
// session with the container's sampler settings (encoder/core, as wtex-eval
// does) when it is given one.
#pragma once

#include <filesystem>

#include "common/container/container_reader.h"
#include "common/core/result.h"

namespace wtex::runtime::window {

// InvalidArgument for texel-session containers and held-out encodes (their
// ratio counts only the kept samples: wtex-eval --holdout reports it);
// InvalidData when the session is not the container's object.
Result<uint64_t> session_raw_bytes(const container::ContainerView& c, const std::filesystem::path& session);

}  // namespace wtex::runtime::window
