#include "bench/accuracy_time/float16_container.h"

#include "common/container/container_reader.h"
#include "common/container/container_writer.h"
#include "common/container/float16.h"

namespace wtex::bench {

Result<container::Float16Rounding> write_float16_copy(const std::filesystem::path& input, const std::filesystem::path& output) {
  auto c = container::read_container(input);
  if (!c) return c.error();
  const container::ContainerView& v = c->view();
  if (!v.coefficients)
    return make_error(ErrorCode::InvalidArgument, input.string() + ": no coefficients section to round to float16");
  const container::CoefficientsView& cv = *v.coefficients;

  container::ContainerContents out;
  out.metadata = v.metadata;
  out.mesh = v.mesh;
  out.atlas = v.atlas;
  out.diffuse = v.diffuse;
  out.specular = v.specular;
  container::Float16Rounding stats;
  out.coefficients = container::float16_rounded_coefficients(cv, &stats);
  auto st = container::write_container(output, out);
  if (!st) return make_error(st.error().code(), output.string() + ": " + st.error().detail());
  return stats;
}

}  // namespace wtex::bench
