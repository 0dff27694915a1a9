// The one place that knows every encoding method (after pbrt-v4's
// integrator factory): a new method adds its class and a line here.
#pragma once

#include <memory>

#include "encoder/core/encode_options.h"
#include "encoder/core/method.h"

namespace wtex::encoder {

// Refuses, before any work, every option that no session can make valid: a
// budget out of range, a method/storage/budget combination the method does
// not support, a patch size or level count out of range. InvalidArgument
// naming the option.
Status validate(const EncodeOptions& options);

// The method object for options.method (validate() first).
std::unique_ptr<Method> make_method(const EncodeOptions& options);

}  // namespace wtex::encoder
