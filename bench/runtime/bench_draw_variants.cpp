// What each part of the draw costs, measured side by side in one process:
// one Viewer per variant of shaders/shade.frag (a copy of shaders/ with one
// text edit, compiled with glslangValidator) or of the draw options, all
// drawing the same views one after another. Separate processes move by
// 15-20 % between runs on a loaded 2-core machine, more than most single
// changes; within one process the per-view ratio to the built-in shader is
// stable to a few percent (the "recompiled" row, which changes nothing,
// shows how stable). A program that prints figures, not a timed test.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/core/median.h"
#include "runtime/viewer.h"

namespace {
namespace fs = std::filesystem;
using namespace wtex::runtime;

struct Edit {
  const char* file;     // under shaders/
  const char* find;     // must occur in the file
  const char* replace;  // replaces its first occurrence
};

struct Variant {
  const char* name;
  std::vector<Edit> edits;  // none and !recompile: the built-in SPIR-V
  bool recompile = false;   // compile the unedited sources (checks the method)
  FrameFormat format = FrameFormat::Half;
  bool clear_object_rect = true;
  // The packed RGBA32F residual atlas (one fetch per slot); false: the tiled
  // R32F one a GPU gets (one fetch per channel), ViewerBenchOptions::alias_residual_atlas.
  bool packed_atlas = true;
  // llvmpipe's rasterizer and compute threads for this viewer's device
  // (LP_NUM_THREADS, read when the device is created); null: the driver's
  // default, one per core. With one thread the binning and the rasterizing
  // run one after the other, so the time is the draw's CPU work.
  const char* lp_threads = nullptr;
};

constexpr const char* kOneThread = "as built, one llvmpipe thread (LP_NUM_THREADS=1)";
constexpr const char* kOneThreadTwoSlots = "two residual slots, one llvmpipe thread";

std::vector<Variant> variants() {
  // The draw of the smooth orbit, which blends two atlas slots.
  const std::vector<Edit> two_slots = {{"shade.frag", "layout(constant_id = 3) const uint RESIDUAL_SLOTS = 1u;",
                                        "layout(constant_id = 3) const uint RESIDUAL_SLOTS_SPEC = 1u;\nconst uint RESIDUAL_SLOTS = 2u;"}};
  return {
      {"as built", {}},
      {"as built, recompiled from shaders/", {}, true},
      {"light loop bound read from the uniform buffer",
       {{"shade.frag", "i < LIGHT_COUNT;", "i < frame.light_count;"}}},
      {"llvmpipe's atan(s, c) for the lobe angle",
       {{"brdf.glsl", "  float ac = abs(c);\n", "  if (s == 0.0 && c == 0.0) return 0.0;\n  return atan(s, c);\n  float ac = abs(c);\n"}}},
      {"no albedo fetch (K_d = 0.5)",
       {{"shade.frag", "vec3 kd = HW_FILTER ? texture(albedo, uvc).rgb", "vec3 kd = HW_FILTER ? vec3(0.5)"}}},
      {"no residual fetches",
       {{"shade.frag", "vec3 s = HW_FILTER ? texture(residual, vec3(uvc, float(k))).rgb", "vec3 s = HW_FILTER ? vec3(0.0)"},
        {"shade.frag", "float s = HW_FILTER ? texture(residual, vec3(uvc, float(layer))).r", "float s = HW_FILTER ? 0.0"}}},
      {"no specular lobe", {{"shade.frag", "if (LOBE == WTEX_LOBE_SIMPLE) specular +=", "if (false) specular +="}}},
      {"two residual slots", two_slots},
      {"albedo and residual fetches only (no reflection model)",
       {{"shade.frag", "out_color = vec4(color, 1.0);", "out_color = vec4(kd + r, 1.0);"}}},
      {"constant colour (no fetch, no reflection model)",
       {{"shade.frag", "out_color = vec4(color, 1.0);", "out_color = vec4(0.5, 0.5, 0.5, 1.0);"}}},
      {"RGBA32F target (--frame-format float)", {}, false, FrameFormat::Float},
      {"whole target cleared every frame", {}, false, FrameFormat::Half, false},
      {"tiled R32F residual atlas (a fetch per channel)", {}, false, FrameFormat::Half, true, false},
      {"tiled R32F residual atlas, two slots", two_slots, false, FrameFormat::Half, true, false},
      {kOneThread, {}, false, FrameFormat::Half, true, true, "1"},
      {kOneThreadTwoSlots, two_slots, false, FrameFormat::Half, true, true, "1"},
  };
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The variant's SPIR-V, or an error naming what went wrong.
std::vector<uint32_t> compile_variant(const Variant& v, const fs::path& shader_dir, const fs::path& work,
                                      const std::string& glslang, std::string* error) {
  std::error_code ec;
  fs::remove_all(work, ec);
  fs::create_directories(work, ec);
  if (!ec) fs::copy(shader_dir, work, fs::copy_options::recursive, ec);
  if (ec) {
    *error = "cannot copy " + shader_dir.string() + " to " + work.string() + ": " + ec.message();
    return {};
  }
  for (const Edit& e : v.edits) {
    const fs::path file = work / e.file;
    std::string text = read_text(file);
    const size_t at = text.find(e.find);
    if (at == std::string::npos) {
      *error = std::string("'") + e.find + "' is not in shaders/" + e.file +
               ": the shader changed, update this variant in bench/runtime/bench_draw_variants.cpp";
      return {};
    }
    text.replace(at, std::string(e.find).size(), e.replace);
    std::ofstream(file, std::ios::binary) << text;
  }
  const fs::path spv = work / "shade.frag.spv", log = work / "glslang.log";
  const std::string cmd = "'" + glslang + "' -V --target-env vulkan1.1 -o '" + spv.string() + "' '" +
                          (work / "shade.frag").string() + "' > '" + log.string() + "' 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    *error = "glslangValidator failed on the edited shader:\n" + read_text(log);
    return {};
  }
  const std::string bytes = read_text(spv);
  std::vector<uint32_t> words(bytes.size() / 4);
  std::copy_n(bytes.data(), words.size() * 4, reinterpret_cast<char*>(words.data()));
  return words;
}

using wtex::median;

// Sets LP_NUM_THREADS while a viewer's device is created and puts back what
// was there (the variable is read once, when llvmpipe creates its screen).
class ScopedLpThreads {
 public:
  explicit ScopedLpThreads(const char* threads) : set_(threads != nullptr) {
    if (!set_) return;
    if (const char* old = std::getenv("LP_NUM_THREADS")) old_ = old;
    setenv("LP_NUM_THREADS", threads, 1);
  }
  ~ScopedLpThreads() {
    if (!set_) return;
    if (old_) setenv("LP_NUM_THREADS", old_->c_str(), 1);
    else unsetenv("LP_NUM_THREADS");
  }

 private:
  bool set_;
  std::optional<std::string> old_;
};

// The least time a frame could take on this machine's cores if the work a
// single llvmpipe thread does were spread over all of them with no
// overhead: one thread's time divided by the cores. A frame target below
// it cannot be met by scheduling, only by doing less work.
void print_floor(const std::vector<Variant>& vs, const std::vector<double>& redraw,
                 const std::vector<double>& decode) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());  // 0: unknown, take 1
  size_t one = vs.size(), two = vs.size();
  for (size_t k = 0; k < vs.size(); ++k) {
    if (std::string(vs[k].name) == kOneThread) one = k;
    if (std::string(vs[k].name) == kOneThreadTwoSlots) two = k;
  }
  if (one == vs.size() || two == vs.size()) return;
  std::printf("one llvmpipe thread: redraw %.2f ms, two-slot redraw %.2f ms, new-view decode %.2f ms "
              "(as built: %.2f ms decode)\n",
              redraw[one], redraw[two], decode[one], decode[0]);
  std::printf("floor on %u cores (one thread's work spread over every core, no overhead): redraw %.2f ms, "
              "new view (decode + redraw) %.2f ms, smooth-orbit redraw (two slots) %.2f ms\n",
              cores, redraw[one] / cores, (decode[one] + redraw[one]) / cores, redraw[two] / cores);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Draw cost of shader and target variants, side by side in one process (wtex-view runtime)"};
  std::string input, device, shader_dir = WTEX_SHADER_DIR, glslang = WTEX_GLSLANG;
  uint32_t width = 1280, height = 720, views = 24;
  bool validation = false;
  app.add_option("container", input, "the .wtex file")->required();
  app.add_option("--views", views, "views drawn by every variant (the first 8 warm up and are not counted)");
  app.add_option("--width", width, "frame width");
  app.add_option("--height", height, "frame height");
  app.add_option("--device", device, "Vulkan device index or name");
  app.add_option("--shader-dir", shader_dir, "the shaders/ folder the variants edit");
  app.add_option("--glslang", glslang, "glslangValidator to compile them with");
  app.add_flag("--validation", validation, "enable validation (slower; off for timing); any message fails the run");
  app.footer("Each row: the median over views of the variant's redraw (GPU timestamps, no decode), the median "
             "of its ratio to 'as built' for the same view, and the median decode of a new view (the frame before "
             "the redraw). Views are 8 azimuths between captured samples, cycled. On llvmpipe two rows run with one "
             "thread (LP_NUM_THREADS=1): their time is the CPU work, and the last line divides it by the cores.");
  CLI11_PARSE(app, argc, argv);
  constexpr uint32_t kAzimuths = 8;
  if (views <= kAzimuths) {
    std::fprintf(stderr, "bench_draw_variants: --views must be more than %u (the first %u warm up)\n", kAzimuths,
                 kAzimuths);
    return 1;
  }

  const fs::path work_root = fs::temp_directory_path() / ("wtex_draw_variants_" + std::to_string(getpid()));
  const std::vector<Variant> vs = variants();
  // One device per llvmpipe thread setting (read when the device is made);
  // every variant with that setting draws on it.
  std::map<std::string, std::unique_ptr<Context>> contexts;
  std::vector<std::unique_ptr<Viewer>> viewers;
  for (size_t k = 0; k < vs.size(); ++k) {
    ViewerOptions o;
    o.frame_format = vs[k].format;
    ViewerBenchOptions b;
    b.clear_object_rect = vs[k].clear_object_rect;
    b.alias_residual_atlas = vs[k].packed_atlas;
    if (!vs[k].edits.empty() || vs[k].recompile) {
      std::string error;
      b.fragment_spirv = compile_variant(vs[k], shader_dir, work_root / std::to_string(k), glslang, &error);
      if (b.fragment_spirv.empty()) {
        std::fprintf(stderr, "bench_draw_variants: variant '%s': %s\n", vs[k].name, error.c_str());
        fs::remove_all(work_root);
        return 1;
      }
    }
    std::unique_ptr<Context>& ctx = contexts[vs[k].lp_threads ? vs[k].lp_threads : ""];
    if (!ctx) {
      ScopedLpThreads threads(vs[k].lp_threads);
      ContextOptions co;
      co.device = device;
      co.validation = validation;
      auto c = Context::create(co);
      if (!c) {
        std::fprintf(stderr, "bench_draw_variants: %s\n", c.error().message().c_str());
        fs::remove_all(work_root);
        return 1;
      }
      ctx = std::move(c.value());
    }
    auto r = Viewer::open(*ctx, input, o, b);
    if (!r) {
      std::fprintf(stderr, "bench_draw_variants: %s\n", r.error().message().c_str());
      fs::remove_all(work_root);
      return 1;
    }
    viewers.push_back(std::move(r.value()));
  }
  fs::remove_all(work_root);

  std::vector<std::vector<double>> draw(vs.size()), ratio(vs.size()), decode(vs.size());
  for (uint32_t i = 0; i < views; ++i) {
    ViewRequest req;
    req.azimuth_deg = 360.0 * ((i % kAzimuths) + 0.37) / kAzimuths;
    req.width = width;
    req.height = height;
    auto view = setup_view(viewers[0]->container(), req);
    if (!view) {
      std::fprintf(stderr, "bench_draw_variants: %s\n", view.error().message().c_str());
      return 1;
    }
    std::vector<double> d(vs.size()), dec(vs.size());
    for (size_t k = 0; k < vs.size(); ++k) {
      // The view's decode first, then the redraw that is timed.
      auto first = viewers[k]->render(view.value());
      if (!first) {
        std::fprintf(stderr, "bench_draw_variants: %s\n", first.error().message().c_str());
        return 1;
      }
      dec[k] = first->decoded ? first->decode_ms : -1;
      auto t = viewers[k]->render(view.value());
      if (!t) {
        std::fprintf(stderr, "bench_draw_variants: %s\n", t.error().message().c_str());
        return 1;
      }
      d[k] = t->draw_ms;
    }
    if (i < kAzimuths) continue;  // warm-up: first frames of every viewer
    for (size_t k = 0; k < vs.size(); ++k) {
      draw[k].push_back(d[k]);
      if (dec[k] >= 0) decode[k].push_back(dec[k]);
      if (d[0] > 0) ratio[k].push_back(d[k] / d[0]);  // d[0] > 0: a render pass that drew the mesh
    }
  }
  std::printf("device            %s\n", viewers[0]->context().device_name().c_str());
  std::printf("container         %s, %ux%u, %u views counted\n", input.c_str(), width, height, views - kAzimuths);
  std::printf("%-55s %12s %10s %12s\n", "variant", "redraw (ms)", "ratio", "decode (ms)");
  std::vector<double> redraw_ms(vs.size()), decode_ms(vs.size());
  for (size_t k = 0; k < vs.size(); ++k) {
    redraw_ms[k] = median(draw[k]);
    decode_ms[k] = median(decode[k]);
    std::printf("%-55s %12.2f %10.3f %12.2f\n", vs[k].name, redraw_ms[k], median(ratio[k]), decode_ms[k]);
  }
  // LP_NUM_THREADS means nothing to another driver.
  if (viewers[0]->context().device_name().find("llvmpipe") != std::string::npos)
    print_floor(vs, redraw_ms, decode_ms);
  uint32_t faults = 0;
  for (const auto& [threads, ctx] : contexts) faults += ctx->validation_faults();
  if (faults > 0) {
    std::fprintf(stderr, "bench_draw_variants: %u Vulkan validation warning(s)/error(s)\n", faults);
    return 1;
  }
  return 0;
}
