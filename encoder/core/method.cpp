#include "encoder/core/method.h"

#include "common/core/atomic_file.h"

namespace wtex::encoder {

Status Method::write(const StageContext& ctx, const BuiltContainer& file, const std::filesystem::path& output) {
  StageClock clock(ctx.report, "write");
  EncodeReport& r = ctx.report;
  r.file_bytes = file.file.size();
  r.container_bytes = file.file.size() - file.mesh_bytes;
  // container_bytes > 0 for any file the writer builds (header and table).
  r.ratio = r.container_bytes > 0 ? static_cast<double>(r.raw_bytes) / static_cast<double>(r.container_bytes) : 0.0;
  // Every process built the same bytes (cluster.h); one writes them.
  if (ctx.session.cluster && ctx.session.cluster->rank() != 0) return ok_status();
  return write_file_atomic(output, file.file.data(), file.file.size());
}

}  // namespace wtex::encoder
