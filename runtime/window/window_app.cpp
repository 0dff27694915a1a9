#include "runtime/window/window_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <map>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>
#include <nlohmann/json.hpp>

#include "common/cli/json_stamp.h"
#include "common/core/atomic_file.h"
#include "common/core/median.h"
#include "common/image/srgb.h"
#include "common/session/session_io.h"
#include "runtime/frame_governor.h"
#include "runtime/frame_loop.h"
#include "runtime/frame_upscale.h"
#include "runtime/texel_patch_frame.h"
#include "runtime/window/axis_controls.h"
#include "runtime/window/captured_photo.h"
#include "runtime/window/container_facts.h"
#include "runtime/window/glfw_window.h"
#include "runtime/window/image_compare.h"
#include "runtime/window/orbit_camera.h"
#include "runtime/window/overlay_panel.h"
#include "runtime/window/reference_cache.h"
#include "runtime/window/session_ratio.h"
#include "runtime/window/texel_window.h"
#include "runtime/window/viewer_script.h"
#include "runtime/window/window_presenter.h"

namespace wtex::runtime::window {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

using wtex::median;

// ImGui's colours are meant as sRGB codes; the swapchain is an sRGB format
// that encodes on write, so the style is converted to linear once.
void linearize_style(ImGuiStyle& style) {
  for (ImVec4& c : style.Colors) {
    c.x = srgb_to_linear(c.x);
    c.y = srgb_to_linear(c.y);
    c.z = srgb_to_linear(c.z);
  }
}

// Everything that belongs to one opened container: a dropped file replaces
// it whole, while the window, the Vulkan context and the presenter stay.
struct OpenedContainer {
  std::unique_ptr<Viewer> viewer;
  std::optional<CameraRig> rig;  // none for a texel-session container: it has no camera
  bool texel = false;            // runtime/window/texel_window.h
  ContainerFacts facts;
  std::filesystem::path path;
};

// The window is a FrameSource of the one frame loop (runtime/frame_loop.h):
// per frame it takes the input and the script, plans the view to render,
// draws the overlay and picks what the presenter shows.
class App : public FrameSource {
 public:
  explicit App(const WindowAppOptions& o) : o_(o), mode_(o.mode), budget_(o.budget), governor_(o.frame_budget_ms) {}
  int run();

  Result<bool> keep_going() override;
  void idle() override { glfwWaitEventsTimeout(0.05); }
  Result<std::optional<FramePlan>> plan_frame() override;
  Status rendered(const Result<FrameTimings>& timings, double wall_ms) override;
  Result<Frame> compose_frame() override;
  Status presented(const Result<bool>& shown, double wall_ms) override;

 private:
  Status start_window();  // the window, ImGui, the Vulkan context and the presenter, once
  void end_window();
  Result<OpenedContainer> open_container(const std::filesystem::path& path);
  Status adopt(OpenedContainer&& opened);
  Status open_dropped(const std::filesystem::path& path);
  void handle_input(const InputEvents& ev);
  void run_script();
  void set_mode(DisplayMode m);
  void set_budget(double b);
  void request_screenshot(const std::filesystem::path& path, bool overlay);
  std::filesystem::path next_free_screenshot_name();
  // The light drag (mouse or script): along the light axes, or without
  // any, a rotation of the rig's lights about the target.
  void move_light(double d_first, double d_second);
  // The orbit (mouse or script): the rig's, or on a texel container the
  // view axes, as the light drag moves the light axes.
  void orbit(double d_azimuth, double d_elevation);
  // A camera action on a texel container: says there is no camera.
  Status no_camera(const char* action) const;
  Status plan_texel_frame();
  void set_axis(const std::string& name, double value);
  // The scale of a frame of `view`: the governor's while the view moves, 1
  // when input stopped or a screenshot is pending.
  double plan_scale(const ViewSetup& view);
  Status update_probe();
  // The ratio's raw bytes from --session: started with the first container,
  // taken into its facts when the worker is done (block: wait for it).
  void start_session_count();
  void collect_session_count(bool block);
  // The GPU decode ms of `view` (at the budget, full mode), median of
  // kProbeDecodes decodes: `first`, the probe's render, if it decoded, then
  // fresh decodes (Viewer::forget_decoded).
  Result<double> median_decode_ms(const ViewSetup& view, const FrameTimings& first);
  // The probe's frame against the captured photograph of its view (--session).
  void compare_with_photograph(const ImageF& frame, const ImageF& coverage);
  static constexpr int kProbeDecodes = 5;
  void note(const std::string& text, bool error);
  PanelModel panel_model() const;
  void apply(const PanelActions& a);
  Status write_timings() const;
  Error named(const Error& e) const;  // the error with the container's path in front
  void end_imgui_frame();

  WindowAppOptions o_;
  std::unique_ptr<GlfwWindow> window_;
  bool imgui_started_ = false, imgui_glfw_started_ = false, imgui_frame_open_ = false;
  // The program's device and the presenter on it: made once, kept while
  // containers are opened and replaced.
  std::unique_ptr<Context> ctx_;
  std::unique_ptr<WindowPresenter> presenter_;
  OpenedContainer opened_;
  OrbitCamera cam_;
  DisplayMode mode_;
  double budget_;
  bool dirty_ = true;
  bool moved_ = false;  // camera, light, axes or budget changed since the last planned frame
  FrameGovernor governor_;
  double last_scale_ = 1.0;           // of the frame on screen
  std::vector<double> shown_positions_;  // its point on the sampling axes
  uint32_t width_ = 0, height_ = 0;
  InputEvents events_;  // of this frame
  // Live figures.
  FrameTimings last_{};
  double decode_ms_ = 0, frame_wall_ms_ = 0;
  std::map<std::pair<int, int>, BudgetPoint> points_;  // by captured view and budget in 0.1 % steps
  bool collapsed_ = false;                              // the overlay panel (H)
  std::optional<std::future<Result<uint64_t>>> session_count_;  // session_raw_bytes of the first container
  std::string session_error_;
  std::optional<Session> session_;  // --session, while the first container is open
  std::map<std::pair<uint32_t, int64_t>, Result<ImageF>> photos_;  // by view and grid point
  ReferenceCache refs_;
  struct Probe {
    ReferenceKey key;
    double budget = -1;
    Comparison cmp;
    std::optional<Comparison> photo;  // against the captured photograph (--session)
    std::string photo_note;           // how the photograph was compared, or why not
    ImageF heat;
    bool valid = false;
    std::string error;
  } probe_;
  bool probe_waiting_ = false;
  // Messages and screenshots.
  std::string message_;
  bool message_is_error_ = false;
  std::optional<ScreenshotRequest> shot_;
  std::optional<ScreenshotRequest> shot_sent_;  // the one handed to this frame's present
  int screenshot_counter_ = 0;
  ImageF blank_{1, 1, 3};  // shown while there is nothing else (error mode before its heat map)
  ImageF texel_frame_;     // the patch of a texel container, composed on the CPU
  // Script.
  std::vector<ScriptAction> script_;
  size_t next_action_ = 0;
  std::optional<Clock::time_point> script_start_;
  std::optional<std::filesystem::path> pending_open_;
  bool quit_ = false;
  // Exit figures.
  std::vector<double> wall_ms_, gpu_frame_ms_, decode_ms_all_, render_wall_ms_, present_wall_ms_, scales_;
  uint32_t frames_ = 0;
  Clock::time_point last_frame_ = Clock::now();
};

Error App::named(const Error& e) const { return make_error(e.code(), opened_.path.string() + ": " + e.detail()); }

Result<OpenedContainer> App::open_container(const std::filesystem::path& path) {
  OpenedContainer s;
  s.path = path;
  ViewerOptions vo;
  vo.mode = shader_mode(mode_);
  vo.budget = budget_;
  vo.cull_back_faces = o_.cull_back_faces;
  vo.precision = o_.precision;
  vo.frame_format = o_.frame_format;
  auto v = Viewer::open(*ctx_, path, vo);
  if (!v) return v.error();
  s.viewer = std::move(v.value());
  s.texel = is_texel_container(s.viewer->container());
  if (!s.texel) {
    auto rig = CameraRig::make(s.viewer->container());
    if (!rig) return make_error(rig.error().code(), path.string() + ": " + rig.error().detail());
    s.rig.emplace(std::move(rig.value()));
  }
  std::error_code ec;
  const uint64_t bytes = std::filesystem::file_size(path, ec);
  s.facts = container_facts(s.viewer->container(), path.filename().string(), ec ? 0 : bytes);
  return s;
}

void App::start_session_count() {
  if (!o_.session) return;
  if (auto s = load_session(*o_.session); s) session_.emplace(std::move(s.value()));
  else note("photograph: " + s.error().message(), true);
  const container::ContainerView* c = &opened_.viewer->container();  // alive until collect_session_count(true)
  session_count_.emplace(std::async(std::launch::async, [c, dir = *o_.session] { return session_raw_bytes(*c, dir); }));
}

void App::collect_session_count(bool block) {
  if (!session_count_) return;
  if (!block && session_count_->wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  Result<uint64_t> raw = session_count_->get();
  session_count_.reset();
  if (raw) opened_.facts.raw_bytes = raw.value();
  else note("ratio: " + (session_error_ = raw.error().message()), true);
}

Status App::adopt(OpenedContainer&& opened) {
  collect_session_count(true);  // it reads the old container
  refs_.clear();  // the references belong to the old container
  // The last window frame may still be blitting the old viewer's target.
  WTEX_TRY(presenter_->wait_idle());
  opened_ = std::move(opened);
  cam_ = opened_.rig ? opened_.rig->initial() : OrbitCamera{};
  if (o_.view_index) {
    if (auto st = opened_.rig ? opened_.rig->jump_to_view(cam_, *o_.view_index) : no_camera("--view-index"); !st)
      note(st.error().message(), true);
  }
  probe_ = Probe{};
  points_.clear();
  dirty_ = true;
  window_->set_title("wtex-view — " + opened_.path.filename().string());
  return ok_status();
}

Status App::open_dropped(const std::filesystem::path& path) {
  // The old container stays open until the new one has, on the same device:
  // a bad file costs nothing and the window goes on showing the old one.
  refs_.wait();
  auto opened = open_container(path);
  if (!opened) {
    note("cannot open " + path.string() + ":\n" + opened.error().message(), true);
    return ok_status();
  }
  o_.view_index.reset();
  o_.session.reset();  // --session belongs to the first container
  session_.reset();
  photos_.clear();
  opened_.facts.raw_bytes = 0;
  session_error_.clear();
  WTEX_TRY(adopt(std::move(opened.value())));  // fails only with the device
  note("opened " + path.string(), false);
  return ok_status();
}

void App::note(const std::string& text, bool error) {
  message_ = text;
  message_is_error_ = error;
  std::fprintf(stderr, "wtex-view: %s\n", text.c_str());
}

void App::set_mode(DisplayMode m) {
  if (m == DisplayMode::Error && opened_.texel) {
    note("mode error: the heat map compares with a captured view, and a texel-session container has none", true);
    return;
  }
  mode_ = m;
  opened_.viewer->set_mode(shader_mode(m));
  dirty_ = true;
}

void App::set_budget(double b) {
  b = std::clamp(b, 0.001, 1.0);
  if (b == budget_) return;
  if (auto st = opened_.viewer->set_budget(b); !st) {
    note(st.error().message(), true);
    return;
  }
  budget_ = b;
  dirty_ = true;
  moved_ = true;
}

void App::move_light(double d_first, double d_second) {
  if (!move_light_axes(cam_, opened_.viewer->container().metadata.sampling_axes, shown_positions_, d_first, d_second) &&
      opened_.rig)
    opened_.rig->move_light(cam_, d_first, d_second);
}

void App::orbit(double d_azimuth, double d_elevation) {
  if (opened_.rig) return opened_.rig->orbit(cam_, d_azimuth, d_elevation);
  move_axes_of_role(cam_, opened_.viewer->container().metadata.sampling_axes, container::AxisRole::View,
                    shown_positions_, d_azimuth, d_elevation);
}

Status App::no_camera(const char* action) const {
  return make_error(ErrorCode::InvalidArgument,
                    std::string(action) + ": a texel-session container has no camera or captured views (drag to "
                                          "move the view axes, ctrl-drag the light axes, or use the axis sliders)");
}

void App::set_axis(const std::string& name, double value) {
  if (auto st = set_axis_by_name(cam_, opened_.viewer->container().metadata.sampling_axes, name, value); !st)
    note(st.error().message(), true);
}

void App::request_screenshot(const std::filesystem::path& path, bool overlay) { shot_ = ScreenshotRequest{path, overlay}; }

// The S key never replaces a file (an earlier session's wtex-view-0.png):
// it takes the next name that does not exist yet.
std::filesystem::path App::next_free_screenshot_name() {
  std::filesystem::path p;
  do p = "wtex-view-" + std::to_string(screenshot_counter_++) + ".png";
  while (std::filesystem::exists(p));
  return p;
}

void App::handle_input(const InputEvents& ev) {
  ImGuiIO& io = ImGui::GetIO();
  const CameraRig* rig = opened_.rig ? &*opened_.rig : nullptr;  // null: a texel container
  GLFWwindow* w = window_->handle();
  static double last_x = 0, last_y = 0;
  double x = 0, y = 0;
  glfwGetCursorPos(w, &x, &y);
  int ww = 1, wh = 1;
  glfwGetWindowSize(w, &ww, &wh);
  // Cursor moves in screen units; the frame is in framebuffer pixels (HiDPI).
  const double px = ww > 0 ? double(width_) / ww : 1.0;
  const double dx = (x - last_x) * px, dy = (y - last_y) * px;
  last_x = x;
  last_y = y;
  if (!io.WantCaptureMouse) {
    const bool left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    const bool right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                       glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    const bool ctrl = glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                      glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS ||
                      glfwGetKey(w, GLFW_KEY_LEFT_ALT) == GLFW_PRESS;
    if ((dx != 0 || dy != 0) && (left || right)) {
      if (left && ctrl) move_light(dx * 0.4, dy * 0.4);
      else if ((right || shift) && rig) rig->pan(cam_, dx, dy, width_);
      else if (left) orbit(-dx * 0.3, dy * 0.3);
      dirty_ = moved_ = true;
    }
    if (ev.scroll != 0 && rig) {
      rig->dolly(cam_, std::pow(0.9, ev.scroll));
      dirty_ = moved_ = true;
    }
    if (ev.double_click && rig) {
      rig->recentre(cam_);
      dirty_ = moved_ = true;
    }
  }
  if (io.WantCaptureKeyboard) return;
  for (size_t i = 0; i < ev.keys.size(); ++i) {
    const int k = ev.keys[i];
    Status st = ok_status();
    const bool camera_key = k == GLFW_KEY_F || (k >= GLFW_KEY_0 && k <= GLFW_KEY_9) || k == GLFW_KEY_RIGHT ||
                            k == GLFW_KEY_LEFT || k == GLFW_KEY_UP || k == GLFW_KEY_DOWN;
    if (k == GLFW_KEY_H) {  // the overlay only: the frame has not moved
      collapsed_ = !collapsed_;
      continue;
    }
    if (k == GLFW_KEY_S)
      request_screenshot(next_free_screenshot_name(), ev.key_mods[i] & GLFW_MOD_SHIFT);
    else if (camera_key && !rig) st = no_camera("that key");
    else if (k == GLFW_KEY_F) rig->frame(cam_, width_, height_);
    else if (k >= GLFW_KEY_0 && k <= GLFW_KEY_9) st = rig->jump_to_view(cam_, uint32_t(k - GLFW_KEY_0));
    else if (k == GLFW_KEY_RIGHT || k == GLFW_KEY_LEFT) st = rig->step_axis(cam_, 0, k == GLFW_KEY_RIGHT ? 1 : -1);
    else if (k == GLFW_KEY_UP || k == GLFW_KEY_DOWN) st = rig->step_axis(cam_, 1, k == GLFW_KEY_UP ? 1 : -1);
    else continue;
    if (!st) note(st.error().message(), true);
    dirty_ = moved_ = true;
  }
}

void App::run_script() {
  if (next_action_ >= script_.size() || shot_ || quit_) return;
  if (!script_start_) script_start_ = Clock::now();
  // A heat map, PSNR or ratio still being computed holds the script, so
  // that a screenshot always shows the finished picture.
  if (probe_waiting_ || refs_.busy() || session_count_) return;  // and the ratio's count (--session)
  const double t = ms_since(*script_start_) / 1000.0;
  const CameraRig* rig = opened_.rig ? &*opened_.rig : nullptr;  // null: a texel container
  // One action per frame: every action is seen (and measured) on screen
  // before the next one runs.
  if (next_action_ < script_.size() && script_[next_action_].at_seconds <= t) {
    // quit waits for the governor's refinement of a scaled frame (the next
    // frame, plan_frame), so a script ends on a full-resolution frame
    // however late its actions ran.
    if (script_[next_action_].verb == ScriptVerb::Quit && last_scale_ < 1.0) return;
    const ScriptAction& a = script_[next_action_++];
    Status st = ok_status();
    switch (a.verb) {
      case ScriptVerb::Orbit: orbit(a.a, a.b); break;
      case ScriptVerb::Pan: rig ? rig->pan(cam_, a.a, a.b, width_) : void(st = no_camera("pan")); break;
      case ScriptVerb::Dolly: rig ? rig->dolly(cam_, a.a) : void(st = no_camera("dolly")); break;
      case ScriptVerb::Light: move_light(a.a, a.b); break;
      case ScriptVerb::At: set_axis(a.text, a.a); break;
      case ScriptVerb::View: st = rig ? rig->jump_to_view(cam_, uint32_t(a.a)) : no_camera("view"); break;
      case ScriptVerb::Step: st = rig ? rig->step_axis(cam_, uint32_t(a.a), int(a.b)) : no_camera("step"); break;
      case ScriptVerb::Frame: rig ? rig->frame(cam_, width_, height_) : void(st = no_camera("frame")); break;
      case ScriptVerb::Resize: glfwSetWindowSize(window_->handle(), int(a.a), int(a.b)); return;  // seen next frame
      case ScriptVerb::Budget: set_budget(a.a); break;
      case ScriptVerb::Mode: set_mode(*parse_display_mode(a.text)); break;
      case ScriptVerb::Open: pending_open_ = a.text; return;  // opened before the next frame, like a drop
      case ScriptVerb::Screenshot: request_screenshot(a.text, a.overlay); return;  // this frame is the picture
      case ScriptVerb::Quit: quit_ = true; return;
    }
    if (!st) note("script line " + std::to_string(a.line) + ": " + st.error().message(), true);
    dirty_ = moved_ = true;
  }
}

Status App::update_probe() {
  probe_waiting_ = false;
  if (opened_.texel) return ok_status();  // no captured view to compare with (panel_model says so)
  // Not while dragging: the probe re-renders at the captured view.
  GLFWwindow* w = window_->handle();
  if (!script_start_ && (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS ||
                         glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS))
    return ok_status();
  const CameraRig& rig = *opened_.rig;
  OrbitCamera pc = cam_;
  pc.light_yaw_deg = pc.light_pitch_deg = 0;  // the reference is lit as captured
  if (!pc.captured_view) {
    auto cur = rig.setup(cam_, width_, height_);
    if (!cur) return cur.error();
    WTEX_TRY(rig.jump_to_view(pc, rig.nearest_captured_view(cur->camera_position)));
  }
  ReferenceKey key{*pc.captured_view, pc.grid_point ? int64_t(*pc.grid_point) : -1, width_, height_};
  if (probe_.key == key && probe_.budget == budget_ && (probe_.valid || !probe_.error.empty())) return ok_status();
  auto setup = rig.setup(pc, width_, height_);
  if (!setup) return setup.error();
  const Result<CpuRender>* ref = refs_.get(opened_.viewer->container(), key, setup.value());
  // A script waits for the reference here rather than over idle frames, so
  // a scripted session runs the same frames (and Vulkan calls) however
  // fast the worker is: WindowFaults counts on it. (At most two renders:
  // one for another view that was still running, then this one.)
  for (int i = 0; i < 2 && !ref && !script_.empty(); ++i) {
    refs_.wait();
    ref = refs_.get(opened_.viewer->container(), key, setup.value());
  }
  if (!ref) {
    probe_waiting_ = true;
    return ok_status();
  }
  probe_ = Probe{};
  probe_.key = key;
  probe_.budget = budget_;
  if (!ref->ok()) {
    probe_.error = ref->error().message();
    return ok_status();
  }
  opened_.viewer->set_mode(RenderMode::Full);
  auto t = opened_.viewer->render(setup.value());
  opened_.viewer->set_mode(shader_mode(mode_));
  dirty_ = true;  // the target now holds the probe
  if (!t) return t.error();
  if (t->new_samples > 0) decode_ms_ = t->decode_ms;
  auto img = opened_.viewer->read_frame();
  if (!img) return img.error();
  auto decode = median_decode_ms(setup.value(), t.value());
  if (!decode) return decode.error();
  auto cmp = compare_images(img.value(), ref->value().color, ref->value().coverage);
  if (!cmp) {
    probe_.error = cmp.error().message();
    return ok_status();
  }
  compare_with_photograph(img.value(), ref->value().coverage);
  auto heat = error_heat_map(img.value(), ref->value().color, ref->value().coverage, 0.1f);
  if (!heat) return heat.error();
  probe_.cmp = cmp.value();
  probe_.heat = std::move(heat.value());
  probe_.valid = true;
  points_[{int(key.view), int(std::lround(budget_ * 1000))}] =
      BudgetPoint{int(key.view), budget_, decode.value(), kProbeDecodes, cmp->psnr_db,
                  probe_.photo ? probe_.photo->psnr_db : std::nan("")};
  return ok_status();
}

void App::compare_with_photograph(const ImageF& frame, const ImageF& coverage) {
  if (!session_) return;
  const std::pair<uint32_t, int64_t> at{probe_.key.view, probe_.key.grid_point};
  auto it = photos_.find(at);
  if (it == photos_.end()) it = photos_.emplace(at, captured_photograph(*session_, at.first, at.second)).first;
  if (!it->second) {
    probe_.photo_note = it->second.error().message();
    return;
  }
  const ImageF& photo = it->second.value();
  // The window renders the captured camera at its own size (intrinsics
  // scaled): the photograph is stretched to it, pixel centres on centres.
  const bool same = photo.width == frame.width && photo.height == frame.height;
  const ImageF stretched =
      same ? ImageF{} : upscale_bilinear(photo, photo.width, photo.height, frame.width, frame.height);
  auto cmp = compare_images(frame, same ? photo : stretched, coverage);
  if (!cmp) {
    probe_.photo_note = cmp.error().message();
    return;
  }
  probe_.photo = cmp.value();
  probe_.photo_note = same ? "" : "stretched from " + std::to_string(photo.width) + "x" + std::to_string(photo.height);
}

Result<double> App::median_decode_ms(const ViewSetup& view, const FrameTimings& first) {
  std::vector<double> ms;
  if (first.new_samples > 0) ms.push_back(first.decode_ms);
  opened_.viewer->set_mode(RenderMode::Full);
  while (ms.size() < size_t(kProbeDecodes)) {
    opened_.viewer->forget_decoded();
    auto t = opened_.viewer->render(view);
    if (!t) {
      opened_.viewer->set_mode(shader_mode(mode_));
      return t.error();
    }
    ms.push_back(t->decode_ms);
  }
  opened_.viewer->set_mode(shader_mode(mode_));
  return median(ms);
}

PanelModel App::panel_model() const {
  PanelModel m;
  m.facts = &opened_.facts;
  m.mode = mode_;
  m.budget = budget_;
  m.footprint = budget_footprint(opened_.viewer->container(), budget_);
  m.decode_ms = decode_ms_;
  m.gpu_frame_ms = last_.frame_ms;
  m.wall_frame_ms = frame_wall_ms_;
  m.device = opened_.viewer->context().device_name();
  m.decode_path = opened_.viewer->decode_path();
  m.texel = opened_.texel;
  m.present_mode = presenter_->present_mode_name();
  m.width = width_;
  m.height = height_;
  if (probe_.valid) {
    m.psnr_db = probe_.cmp.psnr_db;
    m.psnr_view = int(probe_.key.view);
    if (probe_.photo) m.photo_psnr_db = probe_.photo->psnr_db;
    m.photo_note = probe_.photo_note;
  }
  m.has_session = session_.has_value();
  m.reference_pending = probe_waiting_ || refs_.busy();
  m.reference_ms = refs_.last_ms();
  m.probe_error = probe_.error;
  for (const auto& [k, p] : points_)
    if (p.view == m.psnr_view) m.points.push_back(p);  // by budget within the view
  m.captured_view = cam_.captured_view ? int(*cam_.captured_view) : -1;
  m.message = message_;
  m.message_is_error = message_is_error_;
  m.validation_faults = opened_.viewer->context().validation_faults();
  const auto& axes = opened_.viewer->container().metadata.sampling_axes;
  for (size_t a = 0; a < axes.size(); ++a) {
    const AxisRange r = axis_range(axes[a]);
    const double v = a < shown_positions_.size() ? shown_positions_[a] : r.lo;
    m.axes.push_back({axes[a].name, container::axis_role_name(axes[a].role), r.lo, r.hi, v});
  }
  m.resolution_scale = last_scale_;
  m.frame_budget_ms = o_.frame_budget_ms;
  m.collapsed = collapsed_;
  m.ratio_pending = session_count_.has_value();
  m.ratio_error = session_error_;
  return m;
}

void App::apply(const PanelActions& a) {
  if (a.mode) set_mode(*a.mode);
  if (a.budget) set_budget(*a.budget);
  if (a.dismiss_message) message_.clear();
  collapsed_ = a.collapsed;
  if (a.frame && opened_.rig) {
    opened_.rig->frame(cam_, width_, height_);
    dirty_ = true;
  }
  if (a.axis) {
    set_axis(a.axis->first, a.axis->second);
    dirty_ = moved_ = true;
  }
}

double App::plan_scale(const ViewSetup& view) {
  const bool moving = moved_ && !shot_;
  return governor_.next_scale(moving, opened_.viewer->would_decode_new_sample(view));
}

Status App::write_timings() const {
  if (o_.timings.empty()) return ok_status();
  const Viewer* v = opened_.viewer.get();
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& [k, p] : points_)
    pts.push_back({{"view", p.view}, {"budget", p.budget}, {"decode_ms", p.decode_ms}, {"decodes", p.decodes},
                   {"psnr_db", p.psnr_db},
                   {"psnr_photo_db", std::isfinite(p.psnr_photo_db) ? nlohmann::json(p.psnr_photo_db) : nlohmann::json()}});
  // The headless file's key names for the same figures (frame_ms_median:
  // the GPU frame), under the same schema.
  nlohmann::json j = {{"device", ctx_ ? ctx_->device_name() : ""},
                      {"frames", frames_},
                      {"wall_frame_ms_median", median(wall_ms_)},
                      {"frame_ms_median", median(gpu_frame_ms_)},
                      {"decode_ms_median", median(decode_ms_all_)},
                      {"render_wall_ms_median", median(render_wall_ms_)},
                      {"present_wall_ms_median", median(present_wall_ms_)},
                      {"renders", render_wall_ms_.size()},
                      {"frame_budget_ms", o_.frame_budget_ms},
                      {"resolution_scale", scales_},
                      {"gpu_frame_ms", gpu_frame_ms_},
                      {"present_mode", presenter_ ? presenter_->present_mode_name() : ""},
                      {"swapchain_recreations", presenter_ ? presenter_->swapchain_recreations() : 0},
                      {"budget_points", pts},
                      {"raw_bytes", opened_.facts.raw_bytes},
                      {"bytes_without_mesh", opened_.facts.bytes_without_mesh},
                      // wtex-encode's ratio; null without --session
                      {"ratio", opened_.facts.raw_bytes > 0 && opened_.facts.bytes_without_mesh > 0
                                    ? nlohmann::json(double(opened_.facts.raw_bytes) /
                                                     double(opened_.facts.bytes_without_mesh))  // both > 0 checked
                                    : nlohmann::json()},
                      {"decode_path", v ? v->decode_path() : ""},
                      {"fp16_clamped", v ? v->fp16_clamped() : 0},
                      {"validation", ctx_ && ctx_->validation_enabled()},
                      {"validation_messages", ctx_ ? ctx_->validation_faults() : 0}};
  cli::stamp_json(j, "wtex-view-timings", 2, "wtex-view");
  return write_file_atomic(o_.timings, j.dump(2) + "\n");
}

Result<bool> App::keep_going() {
  if (window_->should_close() || quit_) return false;
  glfwPollEvents();
  events_ = window_->take_events();
  if (!events_.dropped.empty()) pending_open_ = events_.dropped.back();
  if (pending_open_) {
    const std::filesystem::path path = *pending_open_;
    pending_open_.reset();
    WTEX_TRY(open_dropped(path));
  }
  return !quit_;
}

void App::end_imgui_frame() {
  if (imgui_frame_open_) ImGui::EndFrame();
  imgui_frame_open_ = false;
}

Result<std::optional<FramePlan>> App::plan_frame() {
  if (presenter_->width() != width_ || presenter_->height() != height_) {
    width_ = presenter_->width();
    height_ = presenter_->height();
    dirty_ = true;
  }
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  imgui_frame_open_ = true;
  handle_input(events_);
  run_script();
  if (quit_ && !shot_) {
    end_imgui_frame();
    return std::optional<FramePlan>{};
  }
  if (auto st = update_probe(); !st) return named(st.error());
  collect_session_count(false);
  FramePlan plan;
  // A frame the governor scaled is refined at full resolution as soon as
  // nothing moves, even if nothing else asks for a new frame.
  if (!dirty_ && last_scale_ < 1.0 && !moved_) dirty_ = true;
  if (opened_.texel) {
    moved_ = false;
    if (dirty_) WTEX_TRY(plan_texel_frame());
    return std::optional<FramePlan>(std::move(plan));  // composed on the CPU: nothing for the loop to render
  }
  if (dirty_ && mode_ != DisplayMode::Error) {
    auto setup = opened_.rig->setup(cam_, width_, height_);
    if (!setup) return named(setup.error());
    shown_positions_ = setup->axis_positions;
    const double scale = plan_scale(setup.value());
    plan = FramePlan{opened_.viewer.get(), std::move(setup.value()), scale};
  }
  moved_ = false;
  return std::optional<FramePlan>(std::move(plan));
}

Status App::plan_texel_frame() {
  const auto start = Clock::now();
  auto f = texel_window_frame(*opened_.viewer, cam_.at, width_, height_);
  if (!f) return named(f.error());
  texel_frame_ = std::move(f->image);
  shown_positions_ = std::move(f->axis_positions);
  // The same figures as a rendered mesh frame (the timings of its decode).
  return rendered(f->timings, ms_since(start));
}

Status App::rendered(const Result<FrameTimings>& t, double wall_ms) {
  if (!t) return named(t.error());
  render_wall_ms_.push_back(wall_ms);
  last_ = t.value();
  if (t->new_samples > 0) {  // a new sample or blend, not a top-up of newly visible blocks
    decode_ms_ = t->decode_ms;
    decode_ms_all_.push_back(t->decode_ms);
  }
  gpu_frame_ms_.push_back(t->frame_ms);
  governor_.record(t->resolution_scale, t->decode_ms, t->draw_ms, t->new_samples > 0);
  last_scale_ = t->resolution_scale;
  scales_.push_back(t->resolution_scale);
  dirty_ = false;
  return ok_status();
}

Result<Frame> App::compose_frame() {
  apply(draw_panel(panel_model()));
  ImGui::Render();
  imgui_frame_open_ = false;
  // A heat map still being computed is not what a screenshot asked for: keep the request.
  const bool hold_shot = mode_ == DisplayMode::Error && probe_waiting_;
  shot_sent_ = hold_shot ? std::nullopt : shot_;
  presenter_->set_screenshot(shot_sent_);
  Frame f;
  if (opened_.texel) f.image = &texel_frame_;
  else if (mode_ == DisplayMode::Error && probe_.valid) f.image = &probe_.heat;
  else if (mode_ == DisplayMode::Error || !opened_.viewer->frame_target()) f.image = &blank_;
  else f.viewer = opened_.viewer.get();
  return f;
}

Status App::presented(const Result<bool>& shown, double wall_ms) {
  if (!shown) {
    if (!shot_sent_) return shown.error();
    // A failed screenshot is reported; the window goes on.
    note("screenshot " + shot_sent_->path.string() + ": " + shown.error().message(), true);
    shot_.reset();
    return ok_status();
  }
  if (shown.value()) {
    if (shot_sent_) {
      std::fprintf(stderr, "wtex-view: wrote %s\n", shot_sent_->path.string().c_str());
      shot_.reset();
    }
    ++frames_;
    present_wall_ms_.push_back(wall_ms);
    const double wall = ms_since(last_frame_);
    wall_ms_.push_back(wall);
    frame_wall_ms_ = frames_ == 1 ? wall : 0.9 * frame_wall_ms_ + 0.1 * wall;
  }
  last_frame_ = Clock::now();
  return ok_status();
}

Status App::start_window() {
  // Window size: the capture's unless given, capped so it fits a screen.
  int ww = int(o_.width), wh = int(o_.height);
  {
    auto c = container::read_container(o_.container);
    if (!c) return c.error();
    if (is_texel_container(c->view())) {  // no capture size to follow (texel_window.h)
      if (ww == 0) ww = kTexelWindowWidth;
      if (wh == 0) wh = kTexelWindowHeight;
    } else {
      auto cam = decode::captured_camera(c->view().metadata.extra);
      if (!cam) return make_error(cam.error().code(), o_.container.string() + ": " + cam.error().detail());
      const double s = std::min({1.0, 1280.0 / cam->width, 960.0 / cam->height});  // sizes >= 1 (checked)
      if (ww == 0) ww = std::max(1, int(cam->width * s));
      if (wh == 0) wh = std::max(1, int(cam->height * s));
    }
  }
  auto win = GlfwWindow::create("wtex-view", ww, wh);
  if (!win) return make_error(win.error().code(), win.error().detail() + "; use --headless --out FRAME.png");
  window_ = std::move(win.value());
  WTEX_TRY(add_window_extensions(o_.context));
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  imgui_started_ = true;
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
  ImGui::StyleColorsDark();
  const float scale = window_->content_scale();
  ImGui::GetStyle().ScaleAllSizes(scale);
  ImGui::GetIO().FontGlobalScale = scale;
  linearize_style(ImGui::GetStyle());
  ImGui_ImplGlfw_InitForVulkan(window_->handle(), true);
  imgui_glfw_started_ = true;
  // The program's one device, and the presenter on it (surface, swapchain,
  // ImGui's Vulkan backend), before any container is opened on it.
  auto ctx = Context::create(o_.context);
  if (!ctx) return ctx.error();
  ctx_ = std::move(ctx.value());
  PresenterOptions po;
  po.vsync = o_.vsync;
  auto p = WindowPresenter::create(*ctx_, window_->handle(), po);
  if (!p) return p.error();
  presenter_ = std::move(p.value());
  return ok_status();
}

void App::end_window() {
  refs_.wait();
  collect_session_count(true);
  end_imgui_frame();
  presenter_.reset();           // waits for the device, shuts the ImGui Vulkan backend down
  opened_ = OpenedContainer{};  // the viewer, whose target the last frame showed
  if (imgui_glfw_started_) ImGui_ImplGlfw_Shutdown();
  if (imgui_started_) ImGui::DestroyContext();
  ctx_.reset();
  window_.reset();
}

int App::run() {
  auto fail = [](const std::string& m) {
    std::fprintf(stderr, "wtex-view: %s\n", m.c_str());
    return 1;
  };
  if (!display_available())
    return fail("no display to open a window on (DISPLAY and WAYLAND_DISPLAY are unset); use --headless --out FRAME.png");
  if (o_.script) {
    auto sc = load_script(*o_.script);
    if (!sc) return fail(sc.error().message());
    script_ = std::move(sc.value());
  }
  int rc = 0;
  Status st = start_window();
  if (st) {
    auto first = open_container(o_.container);
    st = first ? adopt(std::move(first.value())) : Status(first.error());
    if (st) start_session_count();
  }
  if (!st) {
    rc = fail(st.error().message());
  } else {
    if (auto loop = run_frame_loop(*this, *presenter_); !loop) rc = fail(loop.error().message());
    refs_.wait();
    collect_session_count(true);  // the timings hold the ratio
    if (auto t = write_timings(); !t && rc == 0) rc = fail(t.error().message());
    const uint32_t faults = ctx_->validation_faults();
    if (faults > 0 && rc == 0) rc = fail(std::to_string(faults) + " Vulkan validation warning(s)/error(s)");
  }
  end_window();
  return rc;
}

}  // namespace

int run_window_app(const WindowAppOptions& options) {
  App app(options);
  return app.run();
}

}  // namespace wtex::runtime::window
