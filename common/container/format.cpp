#include "common/container/format.h"

namespace wtex::container {

const char* section_type_name(uint32_t type) {
  switch (static_cast<SectionType>(type)) {
    case SectionType::Metadata: return "metadata";
    case SectionType::Mesh: return "mesh";
    case SectionType::AtlasLayout: return "atlas";
    case SectionType::Diffuse: return "diffuse";
    case SectionType::Specular: return "specular";
    case SectionType::Coefficients: return "coefficients";
    case SectionType::EigenTexture: return "eigen-texture";
    case SectionType::Jpeg2000: return "jpeg2000";
  }
  return "unknown";
}

}  // namespace wtex::container
