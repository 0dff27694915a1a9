#include "runtime/window/overlay_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

namespace wtex::runtime::window {

namespace {
// Colours are linear: the swapchain encodes to sRGB.
const ImVec4 kRed{0.9f, 0.05f, 0.03f, 1.0f};
const ImVec4 kDim{0.3f, 0.3f, 0.3f, 1.0f};

std::string bytes_text(uint64_t b) {
  char buf[32];
  if (b >= (1u << 20)) std::snprintf(buf, sizeof buf, "%.2f MB", b / 1048576.0);
  else if (b >= 1024) std::snprintf(buf, sizeof buf, "%.1f kB", b / 1024.0);
  else std::snprintf(buf, sizeof buf, "%llu B", static_cast<unsigned long long>(b));
  return buf;
}

// PSNR (y) against decode ms (x) of the budgets tried, joined in budget order.
void budget_plot(const std::vector<BudgetPoint>& pts) {
  const float scale = ImGui::GetIO().FontGlobalScale;
  const ImVec2 size(230 * scale, 110 * scale);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, ImVec2(p0.x + size.x, p0.y + size.y), IM_COL32(8, 8, 10, 255));
  dl->AddRect(p0, ImVec2(p0.x + size.x, p0.y + size.y), IM_COL32(80, 80, 90, 255));
  ImGui::Dummy(size);
  std::vector<BudgetPoint> finite;
  for (const auto& p : pts)
    if (std::isfinite(p.psnr_db)) finite.push_back(p);
  if (finite.empty()) {
    ImGui::TextDisabled("no budget measured yet");
    return;
  }
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& p : finite) {
    x0 = std::min(x0, p.decode_ms), x1 = std::max(x1, p.decode_ms);
    y0 = std::min(y0, p.psnr_db), y1 = std::max(y1, p.psnr_db);
  }
  // A single point or equal values still need a non-zero span to divide by.
  if (x1 - x0 < 1e-6) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-6) y0 -= 0.5, y1 += 0.5;
  const float pad = 8 * scale;
  auto at = [&](const BudgetPoint& p) {
    return ImVec2(p0.x + pad + float((p.decode_ms - x0) / (x1 - x0)) * (size.x - 2 * pad),
                  p0.y + size.y - pad - float((p.psnr_db - y0) / (y1 - y0)) * (size.y - 2 * pad));
  };
  for (size_t i = 1; i < finite.size(); ++i) dl->AddLine(at(finite[i - 1]), at(finite[i]), IM_COL32(90, 140, 220, 255));
  for (const auto& p : finite) dl->AddCircleFilled(at(p), 3 * scale, IM_COL32(250, 200, 60, 255));
  ImGui::Text("PSNR %.1f..%.1f dB", y0, y1);
  ImGui::Text("decode %.1f..%.1f ms", x0, x1);
}
}  // namespace

PanelActions draw_panel(const PanelModel& m) {
  PanelActions act;
  const float scale = ImGui::GetIO().FontGlobalScale;
  ImGui::SetNextWindowPos(ImVec2(8 * scale, 8 * scale), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.8f);
  // Sized to its content, so no figure is clipped; it can be collapsed.
  ImGui::Begin("wtex-view", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  if (!m.message.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, m.message_is_error ? kRed : ImGui::GetStyle().Colors[ImGuiCol_Text]);
    ImGui::TextWrapped("%s", m.message.c_str());
    ImGui::PopStyleColor();
    if (ImGui::SmallButton("dismiss")) act.dismiss_message = true;
    ImGui::Separator();
  }
  int mode = static_cast<int>(m.mode);
  if (ImGui::Combo("mode", &mode, kDisplayModeNames, 6)) act.mode = static_cast<DisplayMode>(mode);
  float pct = float(m.budget * 100);
  if (ImGui::SliderFloat("budget", &pct, 1.0f, 100.0f, "%.0f %% of coefficients")) act.budget = pct / 100.0;
  if (ImGui::SmallButton("frame object (F)")) act.frame = true;
  for (const AxisSlider& a : m.axes) {
    float v = float(a.value);
    const std::string label = a.name + " (" + a.role + ")";
    if (ImGui::SliderFloat(label.c_str(), &v, float(a.lo), float(a.hi), "%.2f")) act.axis = {{a.name, double(v)}};
  }

  ImGui::Separator();
  ImGui::TextDisabled("live");
  ImGui::Text("decode %.2f ms (GPU), %s", m.decode_ms, m.decode_path.c_str());
  ImGui::Text("frame %.2f ms GPU, %.1f ms wall", m.gpu_frame_ms, m.wall_frame_ms);
  ImGui::Text("%ux%u, %s", m.width, m.height, m.present_mode.c_str());
  if (m.frame_budget_ms > 0)
    ImGui::Text("resolution scale %.2f (budget %.0f ms)", m.resolution_scale, m.frame_budget_ms);
  else ImGui::TextDisabled("resolution scale 1 (governor off)");
  ImGui::Text("decoded %llu entries, %s", static_cast<unsigned long long>(m.footprint.entries),
              bytes_text(m.footprint.bytes).c_str());
  if (m.psnr_db) ImGui::Text("PSNR %.2f dB vs view %d", *m.psnr_db, m.psnr_view);
  if (m.reference_pending) ImGui::TextDisabled("computing the reference...");
  else if (m.reference_ms > 0) ImGui::TextDisabled("reference: CPU full decode, %.0f ms", m.reference_ms);
  if (!m.probe_error.empty()) ImGui::TextColored(kRed, "%s", m.probe_error.c_str());
  if (m.captured_view >= 0) ImGui::Text("at captured view %d", m.captured_view);
  if (m.mode == DisplayMode::Error) ImGui::TextDisabled("heat: mean |error| 0 black..0.1 yellow");
  if (m.validation_faults) ImGui::TextColored(kRed, "%u validation messages", m.validation_faults);
  ImGui::Text("PSNR vs decode time per budget:");
  budget_plot(m.points);

  if (m.facts && ImGui::CollapsingHeader("container", ImGuiTreeNodeFlags_DefaultOpen)) {
    const ContainerFacts& f = *m.facts;
    ImGui::Text("%s, %s", f.file.c_str(), bytes_text(f.file_bytes).c_str());
    ImGui::Text("method %s", f.method.c_str());
    ImGui::Text("ratio <= %.1f:1", f.ratio_upper_bound);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("raw bound: every texel of every observed face at every grid sample, 3 bytes");
    for (const auto& [name, b] : f.sections) ImGui::BulletText("%s %s", name.c_str(), bytes_text(b).c_str());
    for (const auto& a : f.axes) ImGui::Text("axis %s", a.c_str());
    if (f.blocks) ImGui::Text("%llu blocks, %llu entries", static_cast<unsigned long long>(f.blocks),
                              static_cast<unsigned long long>(f.entries));
  }
  ImGui::TextColored(kDim, "%s", m.device.c_str());
  ImGui::End();
  return act;
}

}  // namespace wtex::runtime::window
