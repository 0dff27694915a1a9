#include "runtime/residual_decoder.h"

#include <algorithm>

#include "runtime/mallat_decoder.h"
#include "runtime/separable_decoder.h"

namespace wtex::runtime {

Result<DecodePrecision> parse_decode_precision(const std::string& name) {
  if (name == "fp32") return DecodePrecision::Fp32;
  if (name == "fp16") return DecodePrecision::Fp16;
  return make_error(ErrorCode::InvalidArgument, "unknown --precision '" + name + "' (fp32, fp16)");
}

bool ResidualDecoder::reads_raw_coefficients(const container::CoefficientsView& c, bool group_by_sample) {
  return !(group_by_sample && c.decomposition() == container::BlockDecomposition::Separable);
}

namespace {
// Every decode but the grouped separable one reads the raw entries and the
// block table in one binding each: refused when they are not on the device.
Status check_raw_coefficients(const Context& ctx, const GpuContainer& gpu, const container::CoefficientsView& cv,
                              uint64_t binding_bytes) {
  if (!gpu.raw_coefficients)
    return make_error(ErrorCode::InvalidArgument,
                      "this decode reads the raw coefficient entries and block table, which were not uploaded "
                      "(UploadOptions::raw_coefficients off)");
  if (gpu.raw_entries_bound && gpu.block_table_bound) return ok_status();
  const bool entries = !gpu.raw_entries_bound;
  const size_t bytes = entries ? cv.entry_bytes().size() : cv.block_table_bytes().size();
  const uint64_t limit = binding_bytes > 0 ? std::min(binding_bytes, ctx.max_binding_bytes()) : ctx.max_binding_bytes();
  return make_error(ErrorCode::LimitExceeded,
                    std::string(entries ? "the coefficient entries (" : "the coefficient block table (") +
                        std::to_string(bytes) + " bytes) exceed one storage binding's " + std::to_string(limit) +
                        "; only the separable decode with entries grouped by sample splits them across bindings");
}
}  // namespace

Result<std::unique_ptr<ResidualDecoder>> ResidualDecoder::create(const Context& ctx, const GpuContainer& gpu,
                                                                 const container::ContainerView& c,
                                                                 const DecoderOptions& options) {
  if (!c.coefficients) return make_error(ErrorCode::InvalidArgument, "the container has no coefficient blocks");
  if (reads_raw_coefficients(*c.coefficients, options.group_by_sample))
    WTEX_TRY(check_raw_coefficients(ctx, gpu, *c.coefficients, options.binding_bytes));
  if (c.coefficients->decomposition() == container::BlockDecomposition::Separable) {
    auto d = SeparableDecoder::create(ctx, gpu, c, options);
    if (!d) return d.error();
    return std::unique_ptr<ResidualDecoder>(std::move(d.value()));
  }
  if (options.precision == DecodePrecision::Fp16)
    return make_error(ErrorCode::Unsupported,
                      "--precision fp16 needs the separable decomposition (this container is Mallat); use fp32");
  auto d = MallatDecoder::create(ctx, gpu, c);
  if (!d) return d.error();
  return std::unique_ptr<ResidualDecoder>(std::move(d.value()));
}

}  // namespace wtex::runtime
