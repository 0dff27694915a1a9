// What `--texel-density auto` would choose for a capture session: the
// faces per patch side and the texel samples (used texels × views), next
// to fixed m = 16, 8, 4 (docs/performance.md, "Texel density").
//   bench_texel_density SESSION_DIR
#include <cstdio>
#include <map>

#include "common/session/session_io.h"
#include "encoder/core/texel_density.h"

using namespace wtex;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bench_texel_density SESSION_DIR\n");
    return 2;
  }
  auto session = load_session(argv[1]);
  if (!session) return std::fprintf(stderr, "%s\n", session.error().message().c_str()), 1;
  if (!session->camera) return std::fprintf(stderr, "%s: a texel session has no camera views\n", argv[1]), 1;
  auto mesh = load_session_mesh(*session);
  if (!mesh) return std::fprintf(stderr, "%s\n", mesh.error().message().c_str()), 1;
  const std::vector<glm::dmat4> poses = all_view_poses(*session->camera);
  const std::vector<double> fp = encoder::face_footprints_px(*mesh, session->camera->intrinsics, poses);
  const std::vector<uint32_t> sides = encoder::auto_patch_sides(fp);
  std::map<uint32_t, size_t> histogram;
  double pixels = 0;
  for (size_t f = 0; f < sides.size(); ++f) ++histogram[sides[f]], pixels += fp[f];
  const auto& k = session->camera->intrinsics;
  std::printf("%s: %zu faces, %zu views of %dx%d; best-view footprints sum to %.0f px\n", argv[1], sides.size(),
              poses.size(), k.width, k.height, pixels);
  for (const auto& [m, n] : histogram) std::printf("  auto side %2u: %zu faces\n", m, n);
  auto atlas = encoder::pack_mixed_atlas(sides);
  if (!atlas) return std::fprintf(stderr, "%s\n", atlas.error().message().c_str()), 1;
  std::printf("%-8s %14s %14s\n", "layout", "used texels", "atlas texels");
  std::printf("%-8s %14llu %14llu\n", "auto", (unsigned long long)encoder::used_texel_count(sides),
              (unsigned long long)atlas->width * atlas->height);
  for (uint32_t m : {16u, 8u, 4u}) {
    const std::vector<uint32_t> fixed(sides.size(), m);
    auto a = encoder::pack_mixed_atlas(fixed);
    std::printf("m = %-4u %14llu %14llu\n", m, (unsigned long long)encoder::used_texel_count(fixed),
                (unsigned long long)a->width * a->height);
  }
  return 0;
}
