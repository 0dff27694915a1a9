#include "runtime_test_util.h"

#include <gtest/gtest.h>

#include "runtime/view_setup.h"

#include "tests/support/program_runner.h"
#include "tests/support/sphere_scene.h"

#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

namespace runtime_test {

void select_lavapipe() { setenv("VK_DRIVER_FILES", kLavapipeIcd, 0); }

fs::path bin(const std::string& tool) { return wtex_test::program(tool); }

int run(const std::string& cmd, std::string* log) { return wtex_test::run_program(cmd, scratch(), log); }

fs::path scratch() { return wtex_test::process_scratch("wtex_runtime_test"); }

namespace {
// Encoder flags of each container variant.
std::string variant_flags(const std::string& variant) {
  if (variant == "mallat") return " --decomposition mallat --coefficients 20000";
  if (variant == "separable_l2") return " --decomposition separable --levels 2 --coefficients 20000";  // no unrolled shader: loop build
  if (variant == "separable") return " --decomposition separable --coefficients 20000";
  // Few entries per block: the raw entries take fewer bytes than the block table.
  if (variant == "separable_sparse") return " --decomposition separable --coefficients 600";
  throw std::runtime_error("unknown sphere container variant " + variant);
}
}  // namespace

fs::path sphere_container(const std::string& variant) {
  const fs::path dir = scratch() / "sphere";
  const fs::path out = dir / ("sphere_" + variant + ".wtex");
  if (fs::exists(out)) return out;
  fs::create_directories(dir);
  if (fs::exists(dir / "session" / "session.json")) {
    std::string log;
    if (run(bin("wtex-encode").string() + " " + (dir / "session").string() + " -o " + out.string() +
                " -m 8" + variant_flags(variant),
            &log) != 0)
      throw std::runtime_error("wtex-encode failed: " + log);
    return out;
  }
  std::ofstream(dir / "scene.json") << R"({"schema":{"name":"wavetex-scene","version":1},
 "mesh":{"primitive":"sphere","radius":1.0,"rings":10,"segments":20},
 "camera":{"width":160,"height":160,"fov_y_deg":40},
 "rig":{"type":"turntable","view":{"eye":[0,0,4],"target":[0,0,0],"up":[0,1,0]},"steps":36,"step_deg":10,"axis":[0,1,0]},
 "lights":[{"position":[1.0,-1.0,0.0],"frame":"camera","intensity":[1.0,1.0,1.0]}],
 "polarizer":{"angles_deg":[0,90]},
 "material":{"diffuse":{"model":"lambert"},
   "albedo":{"source":"procedural","pattern":"checker","color_a":[0.7,0.5,0.3],"color_b":[0.3,0.4,0.6],"scale":2.0},
   "specular":{"model":"torrance-sparrow","ks":[0.4,0.4,0.4],"sigma":0.15}},
 "effects":{}})";
  std::string log;
  if (run(bin("wtex-simulate").string() + " " + (dir / "scene.json").string() + " -o " + (dir / "session").string() +
              " --quiet",
          &log) != 0)
    throw std::runtime_error("wtex-simulate failed: " + log);
  if (run(bin("wtex-encode").string() + " " + (dir / "session").string() + " -o " + out.string() +
              " -m 8" + variant_flags(variant),
          &log) != 0)
    throw std::runtime_error("wtex-encode failed: " + log);
  return out;
}

fs::path texel_container() {
  static const fs::path out = [] {
    const fs::path dir = scratch() / "texel";
    fs::create_directories(dir);
    std::ifstream in(fs::path(WTEX_SOURCE_DIR) / "assets/scenes/oren-nayar-4d.json");
    nlohmann::json s = nlohmann::json::parse(in);
    for (const char* a : {"light_azimuth", "view_azimuth"}) s["rig"][a].update({{"step", 90}, {"count", 4}});
    for (const char* a : {"light_zenith", "view_zenith"}) s["rig"][a].update({{"start", 10}, {"step", 25}, {"count", 3}});
    std::ofstream(dir / "scene.json") << s.dump();
    std::string log;
    if (run(bin("wtex-simulate").string() + " " + (dir / "scene.json").string() + " -o " + (dir / "session").string() +
                " --quiet",
            &log) != 0)
      throw std::runtime_error("wtex-simulate: " + log);
    const fs::path c = dir / "texel.wtex";
    if (run(bin("wtex-encode").string() + " " + (dir / "session").string() + " -o " + c.string() + " --ratio 10 -q",
            &log) != 0)
      throw std::runtime_error("wtex-encode: " + log);
    return c;
  }();
  return out;
}

const LampContainer& turntable_lights_container() {
  static const LampContainer c = [] {
    LampContainer out;
    const fs::path dir = scratch() / "lamps";
    fs::create_directories(dir);
    wtex_test::SphereSceneSize z;
    z.pixels = 96;
    z.views = 8;
    z.step_deg = 45;
    nlohmann::json scene = wtex_test::sphere_scene_json(z);
    scene["rig"]["type"] = "turntable-lights";
    scene["lights"] = nlohmann::json::parse(R"([{"position": [-2, -1, 0.5], "frame": "camera"},
                                                {"position": [0, -2, 1], "frame": "camera"},
                                                {"position": [2, 1, 0.5], "frame": "camera"}])");
    std::ofstream(dir / "scene.json") << scene.dump();
    out.session = dir / "session";
    out.container = dir / "lamps.wtex";
    std::string log;
    if (run(bin("wtex-simulate").string() + " " + (dir / "scene.json").string() + " -o " + out.session.string() +
                " --quiet",
            &log) != 0)
      throw std::runtime_error("wtex-simulate failed: " + log);
    if (run(bin("wtex-encode").string() + " " + out.session.string() + " -o " + out.container.string() +
                " -m 8 --coefficients 30000 --quiet",
            &log) != 0)
      throw std::runtime_error("wtex-encode failed: " + log);
    return out;
  }();
  return c;
}

void write_with_coefficients(const wtex::container::ContainerView& c, wtex::container::CoefficientSet coefficients,
                             const fs::path& out) {
  wtex::container::ContainerContents cc;
  cc.metadata = c.metadata;
  cc.mesh = c.mesh;
  cc.atlas = c.atlas;
  cc.diffuse = c.diffuse;
  cc.specular = c.specular;
  cc.coefficients = std::move(coefficients);
  auto st = wtex::container::write_container(out, cc);
  if (!st) throw std::runtime_error(out.string() + ": " + st.error().message());
}

wtex::container::CoefficientSet dequantized_coefficients(const wtex::container::CoefficientsView& cv) {
  wtex::container::CoefficientSet set;
  set.encoding = wtex::container::EntryEncoding::Float32;
  set.channels = cv.channels();
  set.decomposition = cv.decomposition();
  set.axes = cv.axes();
  for (size_t b = 0; b < cv.block_count(); ++b) {
    const wtex::container::BlockInfo info = cv.block(b);
    wtex::container::CoefficientBlock block;
    block.face = info.face;
    block.channel = info.channel;
    for (uint64_t i = info.first_entry; i < info.first_entry + info.entry_count; ++i) {
      block.indices.push_back(cv.entry_index(i));
      block.values.push_back(cv.entry_value(info, i));
    }
    set.blocks.push_back(std::move(block));
  }
  return set;
}

wtex::runtime::ViewerOptions test_options() {
  select_lavapipe();
  return {};
}

wtex::runtime::ContextOptions test_context_options() {
  select_lavapipe();
  wtex::runtime::ContextOptions o;
  o.validation = true;
  return o;
}

std::unique_ptr<wtex::runtime::Context> test_context() {
  auto ctx = wtex::runtime::Context::create(test_context_options());
  if (!ctx) throw std::runtime_error("no Vulkan context for the test: " + ctx.error().message());
  return std::move(ctx.value());
}

void render_each(std::unique_ptr<wtex::runtime::Viewer> (&viewers)[2], const wtex::runtime::ViewRequest& request,
                 wtex::ImageF (&frames)[2]) {
  for (int k = 0; k < 2; ++k) {
    auto s = wtex::runtime::setup_view(viewers[k]->container(), request);
    ASSERT_TRUE(s.ok()) << s.error().message();
    ASSERT_TRUE(viewers[k]->render(s.value()).ok());
    auto f = viewers[k]->read_frame(true);
    ASSERT_TRUE(f.ok());
    frames[k] = std::move(f.value());
  }
}

}  // namespace runtime_test
