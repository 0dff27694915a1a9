// One decoder per patch side of an atlas: uniform atlases use the section's
// decoder for every face; mixed-size atlases (docs/container.md §2.3) get a
// decoder for each side present, built once, looked up per face.
#pragma once

#include <array>
#include <optional>

#include "common/container/atlas_section.h"
#include "common/core/result.h"

namespace wtex::decode {

// Decoder is BlockDecoder or PointDecoder (with_patch_side).
template <typename Decoder>
class PatchSideDecoders {
 public:
  static Result<PatchSideDecoders> make(const Decoder& section_decoder, const container::AtlasLayout& atlas) {
    PatchSideDecoders d;
    d.uniform_ = section_decoder;
    d.classes_ = atlas.size_classes;
    for (uint8_t c : atlas.size_classes) {
      if (d.by_class_[c]) continue;  // the atlas reader keeps classes in 1..10
      auto side = section_decoder.with_patch_side(1u << c);
      if (!side) return side.error();
      d.by_class_[c] = std::move(side).value();
    }
    return d;
  }
  // f < the atlas's face count.
  const Decoder& for_face(size_t f) const { return classes_.empty() ? *uniform_ : *by_class_[classes_[f]]; }

 private:
  std::optional<Decoder> uniform_;
  std::vector<uint8_t> classes_;
  std::array<std::optional<Decoder>, 11> by_class_;
};

}  // namespace wtex::decode
