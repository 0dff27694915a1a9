#include "runtime/window/overlay_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "runtime/window/plot_axis.h"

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

std::string tick_text(double v, double step) {
  char buf[24];
  // Whole numbers for whole steps, otherwise as many decimals as the step has.
  const int decimals = step >= 1 ? 0 : std::min(3, int(std::ceil(-std::log10(step))));  // step > 0 (plot_axis)
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// PSNR (y, dB) against the GPU decode time (x, ms) of the budgets tried at
// one captured view, joined in budget order, with ticks on both axes.
void budget_plot(const std::vector<BudgetPoint>& pts, int view) {
  const float scale = ImGui::GetIO().FontGlobalScale;
  const float width = ImGui::GetContentRegionAvail().x;
  const ImVec2 size(width, 120 * scale);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Dummy(size);
  std::vector<BudgetPoint> finite;
  for (const auto& p : pts)
    if (std::isfinite(p.psnr_db) && std::isfinite(p.decode_ms)) finite.push_back(p);
  if (finite.empty()) {
    ImGui::TextDisabled("no budget measured at this view yet");
    return;
  }
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& p : finite) {
    x0 = std::min(x0, p.decode_ms), x1 = std::max(x1, p.decode_ms);
    y0 = std::min(y0, p.psnr_db), y1 = std::max(y1, p.psnr_db);
  }
  const PlotAxis ax = plot_axis(std::min(0.0, x0), x1, 5), ay = plot_axis(y0, y1, 4);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float text_h = ImGui::GetTextLineHeight();
  // Frame: left margin for the dB labels, bottom margin for the ms labels.
  const ImVec2 a(p0.x + 28 * scale, p0.y + 4 * scale), b(p0.x + size.x - 6 * scale, p0.y + size.y - text_h - 2 * scale);
  dl->AddRectFilled(a, b, IM_COL32(8, 8, 10, 255));
  dl->AddRect(a, b, IM_COL32(80, 80, 90, 255));
  // ax.hi > ax.lo and ay.hi > ay.lo (plot_axis spans at least one step).
  auto px = [&](double ms) { return a.x + float((ms - ax.lo) / (ax.hi - ax.lo)) * (b.x - a.x); };
  auto py = [&](double db) { return b.y - float((db - ay.lo) / (ay.hi - ay.lo)) * (b.y - a.y); };
  const ImU32 grid = IM_COL32(40, 40, 48, 255), label = IM_COL32(170, 170, 180, 255);
  for (double t : ax.ticks) {
    dl->AddLine(ImVec2(px(t), a.y), ImVec2(px(t), b.y), grid);
    const std::string s = tick_text(t, ax.step);
    dl->AddText(ImVec2(px(t) - ImGui::CalcTextSize(s.c_str()).x / 2, b.y + 1), label, s.c_str());
  }
  for (double t : ay.ticks) {
    dl->AddLine(ImVec2(a.x, py(t)), ImVec2(b.x, py(t)), grid);
    const std::string s = tick_text(t, ay.step);
    dl->AddText(ImVec2(a.x - ImGui::CalcTextSize(s.c_str()).x - 3 * scale, py(t) - text_h / 2), label, s.c_str());
  }
  for (size_t i = 1; i < finite.size(); ++i)
    dl->AddLine(ImVec2(px(finite[i - 1].decode_ms), py(finite[i - 1].psnr_db)),
                ImVec2(px(finite[i].decode_ms), py(finite[i].psnr_db)), IM_COL32(90, 140, 220, 255));
  for (const auto& p : finite) {
    const ImVec2 c(px(p.decode_ms), py(p.psnr_db));
    dl->AddCircleFilled(c, 3 * scale, IM_COL32(250, 200, 60, 255));
    char pct[16];
    std::snprintf(pct, sizeof pct, "%.0f%%", p.budget * 100);
    dl->AddText(ImVec2(c.x + 4 * scale, c.y - text_h), IM_COL32(250, 200, 60, 255), pct);
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  ImGui::TextWrapped("x: GPU decode ms (median of %d decodes), y: PSNR dB, at view %d; labels: budget",
                     finite.front().decodes, view);
  ImGui::PopStyleColor();
}
}  // namespace

float panel_width(uint32_t window_width, float ui_scale) {
  // Placed 8 px from the left edge, it ends 8 px before 22 % of the window.
  return std::max(1.0f, std::min(280.0f * ui_scale, 0.22f * float(window_width) - 16.0f * ui_scale));
}

namespace {
// Live figures: what the frame cost and what the budget keeps.
void live_figures(const PanelModel& m) {
  ImGui::TextDisabled("live");
  ImGui::TextWrapped("decode %.2f ms (GPU), %s", m.decode_ms, m.decode_path.c_str());
  ImGui::TextWrapped("frame %.2f ms GPU, %.1f ms wall", m.gpu_frame_ms, m.wall_frame_ms);
  ImGui::TextWrapped("%ux%u, %s", m.width, m.height, m.present_mode.c_str());
  if (m.frame_budget_ms > 0)
    ImGui::TextWrapped("resolution scale %.2f (budget %.0f ms)", m.resolution_scale, m.frame_budget_ms);
  else ImGui::TextDisabled("resolution scale 1 (governor off)");
  ImGui::TextWrapped("decoded %llu entries, %s", static_cast<unsigned long long>(m.footprint.entries),
                     bytes_text(m.footprint.bytes).c_str());
  if (m.captured_view >= 0) ImGui::Text("at captured view %d", m.captured_view);
  if (m.validation_faults) ImGui::TextColored(kRed, "%u validation messages", m.validation_faults);
}

// The PSNR of the probe, saying what it compares, and the plot.
void accuracy(const PanelModel& m) {
  if (m.texel) {
    ImGui::TextWrapped("PSNR: not measured for texel containers (wtex-eval --at scores a point)");
    return;
  }
  if (m.psnr_db)
    ImGui::TextWrapped("PSNR %.2f dB: GPU decode at this budget vs CPU full decode, captured view %d", *m.psnr_db,
                       m.psnr_view);
  if (m.photo_psnr_db)
    ImGui::TextWrapped("PSNR %.2f dB: the same vs the captured photograph (I_d + I_s%s%s)", *m.photo_psnr_db,
                       m.photo_note.empty() ? "" : ", ", m.photo_note.c_str());
  else if (m.has_session && !m.photo_note.empty())
    ImGui::TextColored(kRed, "photograph: %s", m.photo_note.c_str());
  else if (!m.has_session && m.psnr_db)
    ImGui::TextDisabled("--session DIR adds the PSNR against the photograph");
  if (m.reference_pending) ImGui::TextDisabled("computing the CPU reference...");
  else if (m.reference_ms > 0) ImGui::TextDisabled("CPU reference render: %.0f ms", m.reference_ms);
  if (!m.probe_error.empty()) ImGui::TextColored(kRed, "%s", m.probe_error.c_str());
  if (m.mode == DisplayMode::Error) ImGui::TextDisabled("heat: mean |error| 0 black..0.1 yellow");
  budget_plot(m.points, m.psnr_view);
}

void container_panel(const PanelModel& m) {
  const ContainerFacts& f = *m.facts;
  // The ratio first, as wtex-encode prints it (needs --session).
  if (m.ratio_pending) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("ratio: counting the session's valid samples...");
    ImGui::PopStyleColor();
  }
  else if (!m.ratio_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TextWrapped("ratio: %s", m.ratio_error.c_str());
    ImGui::PopStyleColor();
  }
  else ImGui::TextWrapped("%s", ratio_text(f).c_str());
  if (!ImGui::CollapsingHeader("container")) return;
  ImGui::TextWrapped("%s, %s", f.file.c_str(), bytes_text(f.file_bytes).c_str());
  ImGui::Text("method %s", f.method.c_str());
  for (const auto& [name, b] : f.sections) ImGui::BulletText("%s %s", name.c_str(), bytes_text(b).c_str());
  for (const auto& a : f.axes) ImGui::TextWrapped("axis %s", a.c_str());
  if (f.blocks)
    ImGui::Text("%llu blocks, %llu entries", static_cast<unsigned long long>(f.blocks),
                static_cast<unsigned long long>(f.entries));
}
}  // namespace

PanelActions draw_panel(const PanelModel& m) {
  PanelActions act;
  const float scale = ImGui::GetIO().FontGlobalScale;
  const float w = panel_width(uint32_t(ImGui::GetIO().DisplaySize.x), scale);  // ImGui units (screen)
  ImGui::SetNextWindowPos(ImVec2(8 * scale, 8 * scale), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(w, 0), ImVec2(w, 1e6f));
  ImGui::SetNextWindowCollapsed(m.collapsed, ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.8f);
  // A fixed width (the height follows the content) at the left edge, so the
  // middle of the frame stays free; H or the title bar's arrow collapses it.
  const bool open = ImGui::Begin("wtex-view (H: hide)", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  act.collapsed = ImGui::IsWindowCollapsed();
  if (!open) {
    ImGui::End();
    return act;
  }
  ImGui::PushItemWidth(w * 0.45f);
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
  if (ImGui::SliderFloat("budget", &pct, 1.0f, 100.0f, "%.0f %%")) act.budget = pct / 100.0;
  if (!m.texel && ImGui::SmallButton("frame object (F)")) act.frame = true;
  for (const AxisSlider& a : m.axes) {
    float v = float(a.value);
    const std::string label = a.name + " (" + a.role + ")";
    if (ImGui::SliderFloat(label.c_str(), &v, float(a.lo), float(a.hi), "%.2f")) act.axis = {{a.name, double(v)}};
  }
  ImGui::PopItemWidth();
  ImGui::Separator();
  live_figures(m);
  ImGui::Separator();
  accuracy(m);
  if (m.facts) container_panel(m);
  ImGui::TextColored(kDim, "%s", m.device.c_str());
  ImGui::End();
  return act;
}

}  // namespace wtex::runtime::window
