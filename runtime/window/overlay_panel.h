// The Dear ImGui overlay: render mode, the coefficient budget slider, live
// figures, the PSNR-against-decode-time plot and the container's facts.
// It reads a PanelModel and returns what the user changed; it never touches
// the viewer itself.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/window/container_facts.h"
#include "runtime/window/render_choice.h"

namespace wtex::runtime::window {

// One point of the PSNR-against-decode-time plot: one budget at one
// captured view (points of other views are not drawn with it).
struct BudgetPoint {
  int view = -1;
  double budget = 0;
  double decode_ms = 0;  // GPU: the median of `decodes` decodes of the view at this budget
  int decodes = 0;
  double psnr_db = 0;        // against the CPU full decode
  double psnr_photo_db = 0;  // against the captured photograph (NaN without --session)
};

// One sampling axis's slider: its position in the frame on screen.
struct AxisSlider {
  std::string name, role;  // role: "view" | "light" | "other"
  double lo = 0, hi = 0, value = 0;
};

struct PanelModel {
  const ContainerFacts* facts = nullptr;
  DisplayMode mode = DisplayMode::Full;
  double budget = 1;
  BudgetFootprint footprint;
  double decode_ms = 0, gpu_frame_ms = 0, wall_frame_ms = 0;
  std::string device, present_mode, decode_path;
  uint32_t width = 0, height = 0;
  std::optional<double> psnr_db;
  int psnr_view = -1;
  std::optional<double> photo_psnr_db;  // the same frame against the captured photograph
  std::string photo_note;               // "stretched from WxH", or why there is no figure
  bool has_session = false;
  bool reference_pending = false;
  double reference_ms = 0;
  std::string probe_error;
  std::vector<BudgetPoint> points;  // of psnr_view, by increasing budget
  int captured_view = -1;
  std::string message;
  bool message_is_error = false;
  uint32_t validation_faults = 0;
  std::vector<AxisSlider> axes;
  double resolution_scale = 1;  // the frame-time governor's scale of the frame on screen
  double frame_budget_ms = 0;   // its target (0: off)
  bool texel = false;           // a texel-session container: no camera, no captured view to compare with
  bool collapsed = false;       // the panel shows its title bar only (H, or the title bar's arrow)
  bool ratio_pending = false;   // --session's samples still being counted
  std::string ratio_error;
};

struct PanelActions {
  std::optional<DisplayMode> mode;
  std::optional<double> budget;
  bool dismiss_message = false;
  bool frame = false;
  std::optional<std::pair<std::string, double>> axis;  // a slider moved: axis name and value
  bool collapsed = false;                               // the panel's state after this frame
};

// The panel's width in pixels: it ends before a quarter of the window's
// width, so the middle of the frame (where the object is) stays free.
float panel_width(uint32_t window_width, float ui_scale);

// Inside an ImGui frame (between NewFrame and Render).
PanelActions draw_panel(const PanelModel& m);

}  // namespace wtex::runtime::window
