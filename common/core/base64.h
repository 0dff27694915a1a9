// Base64 (RFC 4648 alphabet, '=' padding), for data: URIs.
#pragma once

#include <string>

namespace wtex {

std::string base64_encode(const std::string& in);

}  // namespace wtex
