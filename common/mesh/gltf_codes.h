// The numeric codes of the glTF 2.0 specification that the writers use
// (component types, buffer targets, sampler filters and wraps, primitive
// modes): written once for the session mesh writer and wtex-export.
#pragma once

namespace wtex::gltf_codes {

inline constexpr int kFloat = 5126;
inline constexpr int kUnsignedInt = 5125;
inline constexpr int kArrayBuffer = 34962;
inline constexpr int kElementArrayBuffer = 34963;
inline constexpr int kRepeat = 10497;
inline constexpr int kClampToEdge = 33071;
inline constexpr int kLinear = 9729;
inline constexpr int kLinearMipmapLinear = 9987;
inline constexpr int kTriangles = 4;

}  // namespace wtex::gltf_codes
