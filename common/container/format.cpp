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
  }
  return "unknown";
}

}  // namespace wtex::container
