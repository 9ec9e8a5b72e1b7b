#include "gui/teach_charts.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace mien::gui::teach {

std::vector<LabelRecord>& label_log() {
  static std::vector<LabelRecord> log;
  return log;
}

void label(ImDrawList* draw, ImVec2 box_min, ImVec2 box_size, const std::string& text, ImU32 colour, float align_x) {
  ImVec2 size = ImGui::CalcTextSize(text.c_str());
  // Too wide for its box (a long name, presenter mode): drawn smaller, down to 60 %,
  // rather than cut; wider still, it is logged as overflowing at its drawn size.
  float scale = 1.0f;
  if (size.x > box_size.x && box_size.x > 0) scale = std::max(0.6f, (box_size.x - 0.5f) / size.x);
  size = ImVec2(size.x * scale, size.y * scale);
  const float x = box_min.x + std::max(0.0f, (box_size.x - size.x) * align_x);
  const float y = box_min.y + (box_size.y - size.y) * 0.5f;
  draw->AddText(ImGui::GetFont(), ImGui::GetFontSize() * scale, ImVec2(std::floor(x), std::floor(y)), colour, text.c_str());
  label_log().push_back({text, size, box_min, box_size});
}

ImVec2 tag(ImDrawList* draw, ImVec2 at, const std::string& text, ImU32 colour) {
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  const ImVec2 pad(4, 2);
  const ImVec2 box(size.x + 2 * pad.x, size.y + 2 * pad.y);
  at = ImVec2(std::floor(at.x), std::floor(at.y));
  draw->AddRectFilled(at, ImVec2(at.x + box.x, at.y + box.y), IM_COL32(0, 0, 0, 175), 3.0f);
  draw->AddText(ImVec2(at.x + pad.x, at.y + pad.y), colour, text.c_str());
  label_log().push_back({text, size, at, box});
  return box;
}

ImVec2 tag_centred(ImDrawList* draw, ImVec2 at, const std::string& text, ImU32 colour) {
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  return tag(draw, ImVec2(at.x - size.x / 2 - 4, at.y - size.y / 2 - 2), text, colour);
}

void arrow(ImDrawList* draw, ImVec2 a, ImVec2 b, ImU32 colour, float thickness, float head) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::hypot(dx, dy);
  if (len < 0.5f) {
    draw->AddCircleFilled(b, thickness, colour);
    return;
  }
  const float ux = dx / len, uy = dy / len;
  head = std::min(head, len);
  const ImVec2 neck(b.x - head * ux, b.y - head * uy);
  draw->AddLine(a, neck, colour, thickness);
  draw->AddTriangleFilled(b, ImVec2(neck.x + head * 0.45f * uy, neck.y - head * 0.45f * ux),
                          ImVec2(neck.x - head * 0.45f * uy, neck.y + head * 0.45f * ux), colour);
}

namespace {
ImU32 mix_rgb(const float (*stops)[3], int n, double t) {
  t = std::clamp(t, 0.0, 1.0) * (n - 1);
  const int i = std::min(n - 2, static_cast<int>(t));
  const float f = static_cast<float>(t - i);
  float c[3];
  for (int k = 0; k < 3; ++k) c[k] = stops[i][k] + (stops[i + 1][k] - stops[i][k]) * f;
  return IM_COL32(static_cast<int>(c[0] * 255), static_cast<int>(c[1] * 255), static_cast<int>(c[2] * 255), 255);
}
}  // namespace

ImU32 sequential(double t) {
  // Viridis-like stops: readable on a projector, monotone in lightness.
  static const float stops[][3] = {{0.27f, 0.00f, 0.33f}, {0.23f, 0.32f, 0.55f}, {0.13f, 0.57f, 0.55f},
                                   {0.37f, 0.79f, 0.38f}, {0.99f, 0.91f, 0.14f}};
  return mix_rgb(stops, 5, t);
}

ImU32 diverging(double s) {
  static const float stops[][3] = {{0.15f, 0.40f, 0.95f}, {0.16f, 0.16f, 0.19f}, {0.95f, 0.30f, 0.22f}};
  return mix_rgb(stops, 3, (std::clamp(s, -1.0, 1.0) + 1.0) / 2.0);
}

ImU32 emotion_colour(std::size_t i, int alpha) {
  static const ImU32 rgb[] = {IM_COL32(255, 205, 60, 0), IM_COL32(90, 150, 255, 0), IM_COL32(255, 80, 70, 0),
                              IM_COL32(180, 110, 255, 0), IM_COL32(80, 225, 200, 0), IM_COL32(140, 200, 70, 0)};
  return (rgb[i % 6] & ~IM_COL32_A_MASK) | (static_cast<ImU32>(alpha) << IM_COL32_A_SHIFT);
}

std::string format(const char* fmt, ...) {
  char buffer[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return buffer;
}

void draw_axes(ImDrawList* draw, const Axes& a, int x_ticks, int y_ticks, const char* x_fmt, const char* y_fmt,
               const std::string& x_title, const std::string& y_title, bool fill) {
  const ImU32 grid = IM_COL32(255, 255, 255, 28), frame = IM_COL32(200, 200, 200, 120), text = IM_COL32(210, 210, 215, 255);
  const float line_h = ImGui::GetTextLineHeight();
  if (fill) draw->AddRectFilled(a.min, a.max, IM_COL32(24, 24, 28, 255));
  for (int i = 0; x_ticks > 0 && i <= x_ticks; ++i) {
    const double x = a.x0 + (a.x1 - a.x0) * i / x_ticks;
    const ImVec2 p = a.at(x, a.y0);
    draw->AddLine(ImVec2(p.x, a.min.y), ImVec2(p.x, a.max.y), grid);
    const std::string t = format(x_fmt, x);
    const float w = ImGui::CalcTextSize(t.c_str()).x + 4;
    label(draw, ImVec2(p.x - w / 2, a.max.y + 2), ImVec2(w, line_h), t, text, 0.5f);
  }
  for (int i = 0; y_ticks > 0 && i <= y_ticks; ++i) {
    const double y = a.y0 + (a.y1 - a.y0) * i / y_ticks;
    const ImVec2 p = a.at(a.x0, y);
    draw->AddLine(ImVec2(a.min.x, p.y), ImVec2(a.max.x, p.y), grid);
    const std::string t = format(y_fmt, y);
    const float w = ImGui::CalcTextSize(t.c_str()).x + 4;
    label(draw, ImVec2(a.min.x - w - 2, p.y - line_h / 2), ImVec2(w, line_h), t, text, 1.0f);
  }
  draw->AddRect(a.min, a.max, frame);
  if (!x_title.empty()) {
    const float w = ImGui::CalcTextSize(x_title.c_str()).x + 4;
    label(draw, ImVec2((a.min.x + a.max.x - w) / 2, a.max.y + line_h + 4), ImVec2(w, line_h), x_title, text, 0.5f);
  }
  if (!y_title.empty()) {
    const float w = ImGui::CalcTextSize(y_title.c_str()).x + 4;
    label(draw, ImVec2(a.min.x, a.min.y - line_h - 3), ImVec2(w, line_h), y_title, text, 0.0f);
  }
}

}  // namespace mien::gui::teach
