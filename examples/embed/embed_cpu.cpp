// embed_cpu OBJECT.wtex VIEW OUT.ppm: opens a container through the
// installed wavetex package, prints what it holds, and renders captured view
// VIEW on the CPU into OUT.ppm.
#include <cstdio>
#include <cstdlib>

#include <wavetex/wavetex.h>

#include "ppm.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: embed_cpu OBJECT.wtex VIEW OUT.ppm\n");
    return 2;
  }
  try {
    const wavetex::Object object = wavetex::Object::open(argv[1]);
    const wavetex::ObjectInfo& info = object.info();
    std::printf("wavetex %s: %s, %u faces, atlas %ux%u (patch %u), %u views, lobe %s sigma %.3f\n", wavetex::version(),
                info.method.c_str(), info.face_count, info.atlas_width, info.atlas_height, info.patch_size,
                info.view_count, info.lobe.present ? "yes" : "no", info.lobe.sigma);
    const uint32_t view = static_cast<uint32_t>(std::strtoul(argv[2], nullptr, 10));
    const wavetex::Image albedo = object.albedo_atlas();
    const wavetex::Image frame = object.render_view(view);
    size_t covered = 0;
    for (size_t i = 0; i < size_t(frame.width) * frame.height; ++i) covered += frame.pixels[i * 4 + 3] > 0.5f;
    std::printf("albedo %ux%u, view %u: %ux%u pixels, %zu covered\n", albedo.width, albedo.height, view, frame.width,
                frame.height, covered);
    if (!write_ppm(frame, argv[3])) {
      std::fprintf(stderr, "embed_cpu: cannot write %s\n", argv[3]);
      return 1;
    }
    return covered > 0 ? 0 : 1;
  } catch (const wavetex::Error& e) {
    std::fprintf(stderr, "embed_cpu: %s\n", e.what());
    return 1;
  }
}
