// Step 2, Frame: the face frame on the photo (base, theta, origin, axes) and, beside
// it, the normalization animated: this face and a smaller, tilted copy of it are
// rotated by -theta, moved to the origin and divided by base, and end on one frame.
#include <algorithm>
#include <cmath>
#include <functional>

#include "gui/teach_charts.h"
#include "gui/teach_view.h"
#include "mien/face_frame.h"

namespace mien::gui {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStageSeconds = 1.6;  // per stage; plus a hold at each end
constexpr double kHoldSeconds = 1.0;

ImVec2 to_im(Vec2 v) { return ImVec2(static_cast<float>(v.x), static_cast<float>(v.y)); }

/// The three stages' progress (rotate, move, scale) at time t of the loop.
void stages(double t, double& a, double& b, double& c) {
  // Plays once (a hold, the three stages), then stays at the end: < 0 is the end.
  double s = t < 0 ? 1e9 : t;
  s = std::clamp(s - kHoldSeconds, 0.0, 3 * kStageSeconds) / kStageSeconds;
  auto ease = [](double x) { x = std::clamp(x, 0.0, 1.0); return x * x * (3 - 2 * x); };
  a = ease(s);
  b = ease(s - 1);
  c = ease(s - 2);
}

}  // namespace

bool TeachView::animating(double time) const {
  return settings.step == 2 && time >= 0 && time - settings.animation_start < kHoldSeconds + 3 * kStageSeconds + 0.1;
}

void TeachView::draw_frame(const TeachInputs& in, ImVec2 min, ImVec2 size) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const Schema& schema = *in.schema;
  const Shape& pts = *in.neutral;
  const FaceFrame frame = FaceFrame::of(pts, schema);
  const float line_h = ImGui::GetTextLineHeight();

  // Left: the photo with its frame.
  const ImVec2 left_size(size.x * 0.46f, size.y);
  ImagePanel& panel = photo("frame", in, min, left_size, nullptr, nullptr, nullptr);
  const ImageView& v = panel.view;
  const auto at = [&](Vec2 n) { return v.to_screen(frame.from_normalized(n)); };
  const ImU32 yellow = IM_COL32(255, 220, 60, 255), red = IM_COL32(255, 90, 80, 255), green = IM_COL32(90, 255, 130, 255);
  const ImVec2 l = v.to_screen(pts[static_cast<std::size_t>(schema.frame_left())]);
  const ImVec2 r = v.to_screen(pts[static_cast<std::size_t>(schema.frame_right())]);
  draw->AddLine(l, r, yellow, 3.0f);
  draw->AddCircleFilled(l, 5, yellow);
  draw->AddCircleFilled(r, 5, yellow);
  teach::arrow(draw, at(Vec2(0, 0)), at(Vec2(1, 0)), red, 2.5f);
  teach::arrow(draw, at(Vec2(0, 0)), at(Vec2(0, 1)), green, 2.5f);
  draw->AddCircleFilled(at(Vec2(0, 0)), 5, IM_COL32(255, 255, 255, 255));
  const std::string base_text = teach::format("base = %.1f px (12 to 14)", frame.base);
  const std::string theta_text = teach::format("theta = %.2f deg", frame.theta * 180.0 / kPi);
  const float bw = ImGui::CalcTextSize(base_text.c_str()).x;
  const ImVec2 mid((l.x + r.x) / 2, std::min(l.y, r.y));
  teach::tag(draw, ImVec2(mid.x - bw / 2 - 4, mid.y - 2 * line_h - 16), base_text, yellow);
  teach::tag(draw, ImVec2(mid.x - bw / 2 - 4, mid.y - line_h - 11), theta_text, yellow);
  const ImVec2 o = at(Vec2(0, 0));
  teach::tag(draw, ImVec2(o.x - 30, o.y + 8), "origin (0, 0)", IM_COL32(255, 255, 255, 255));
  const ImVec2 xe = at(Vec2(1, 0));
  teach::tag(draw, ImVec2(xe.x + 6, xe.y - line_h / 2), "x: 1 base", red);
  const ImVec2 ym = at(Vec2(0.12, 0.5));
  teach::tag(draw, ImVec2(ym.x, ym.y - line_h / 2), "y: up the face", green);

  // Right: the normalization of two faces. Face B is this face scaled by 0.6 and turned
  // by 14 degrees: a different size and tilt, the same expression.
  const ImVec2 rmin(min.x + left_size.x + 14, min.y);
  const ImVec2 rsize(size.x - left_size.x - 14, size.y);
  draw->AddRectFilled(rmin, ImVec2(rmin.x + rsize.x, rmin.y + rsize.y), IM_COL32(22, 22, 26, 255), 4.0f);

  Shape b_pts;
  {
    const double s = 0.6, ang = 14.0 * kPi / 180.0;
    const Vec2 c = frame.origin;
    for (const Vec2& p : pts) {
      const Vec2 d = p - c;
      b_pts.push_back(c + s * Vec2(std::cos(ang) * d.x - std::sin(ang) * d.y, std::sin(ang) * d.x + std::cos(ang) * d.y));
    }
  }
  const FaceFrame frame_b = FaceFrame::of(b_pts, schema);

  double a, b, c;
  stages(in.time < 0 ? -1.0 : in.time - settings.animation_start, a, b, c);

  // Display: the two faces start side by side at one common scale (their true size
  // ratio), and end on the common frame, one base = `unit` points, origin at C.
  const float title_h = 4 * line_h + 30;
  const ImVec2 area_min(rmin.x + 8, rmin.y + title_h);
  const ImVec2 area_size(rsize.x - 16, rsize.y - title_h - 8);
  double lo_x = 1e30, hi_x = -1e30, lo_y = 1e30, hi_y = -1e30;
  for (const Vec2& p : pts) lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
  const double span = std::max(hi_x - lo_x, hi_y - lo_y) * 1.25;
  const double k = std::min(area_size.x * 0.5 / span, area_size.y * 0.8 / span);  // display points per pixel
  const Vec2 centre_a((lo_x + hi_x) / 2, (lo_y + hi_y) / 2);
  const Vec2 slot_a(area_min.x + area_size.x * 0.27, area_min.y + area_size.y * 0.45);
  const Vec2 slot_b(area_min.x + area_size.x * 0.75, area_min.y + area_size.y * 0.45);
  const auto display_a = [&](Vec2 p) { return slot_a + k * (p - centre_a); };
  const auto display_b = [&](Vec2 p) { return slot_b + k * (p - centre_a) ; };
  const double unit = std::min(area_size.x / 4.2, area_size.y / 4.0);
  const Vec2 C(area_min.x + area_size.x / 2, area_min.y + area_size.y * 0.62);

  draw->PushClipRect(area_min, ImVec2(area_min.x + area_size.x, area_min.y + area_size.y), true);
  // The common frame's grid (fades in with the last stage).
  const int grid_alpha = static_cast<int>(40 + 60 * c);
  for (int gx = -2; gx <= 2; ++gx) {
    const ImVec2 p0 = to_im(C + Vec2(gx * unit, 1.9 * unit)), p1 = to_im(C + Vec2(gx * unit, -1.9 * unit));
    draw->AddLine(ImVec2(p0.x, std::max(p0.y, area_min.y)), ImVec2(p1.x, std::min(p1.y, area_min.y + area_size.y)),
                  IM_COL32(255, 255, 255, grid_alpha / 2));
  }
  for (int gy = -1; gy <= 2; ++gy) {
    const ImVec2 p = to_im(C - Vec2(0, gy * unit));
    draw->AddLine(ImVec2(area_min.x, p.y), ImVec2(area_min.x + area_size.x, p.y), IM_COL32(255, 255, 255, grid_alpha / 2));
  }
  teach::arrow(draw, to_im(C), to_im(C + Vec2(unit, 0)), IM_COL32(255, 90, 80, 90 + static_cast<int>(150 * c)), 2.0f);
  teach::arrow(draw, to_im(C), to_im(C - Vec2(0, unit)), IM_COL32(90, 255, 130, 90 + static_cast<int>(150 * c)), 2.0f);

  struct Face {
    const Shape* pts;
    FaceFrame frame;
    std::function<Vec2(Vec2)> display;
    ImU32 colour;
    const char* name;
  };
  const Face faces[2] = {{&pts, frame, display_a, IM_COL32(255, 200, 70, 255), "this face"},
                         {&b_pts, frame_b, display_b, IM_COL32(90, 200, 255, 255), "copy: 0.6x, +14 deg"}};
  for (const Face& f : faces) {
    // The first face wide and large, the second thin and small: where they coincide, both show.
    const bool first = &f == &faces[0];
    const float dot = first ? 5.0f : 2.5f, thick = first ? 4.0f : 1.5f;
    const Vec2 o_disp = f.display(f.frame.origin);
    const double base_disp = f.frame.base * k;
    // Rotation by +theta in y-down coordinates is the paper's rotation by -theta (y up).
    const double ang = f.frame.theta * a;
    const double scale = 1.0 + (unit / base_disp - 1.0) * c;
    const Vec2 shift = o_disp + (C - o_disp) * b;
    const auto place = [&](Vec2 p_pixels) {
      const Vec2 d = f.display(p_pixels) - o_disp;
      return shift + scale * Vec2(std::cos(ang) * d.x - std::sin(ang) * d.y, std::sin(ang) * d.x + std::cos(ang) * d.y);
    };
    // Outline the mouth and eyes so each face reads as a face.
    for (const auto& [i, j] : in.schema->contour_edges())
      draw->AddLine(to_im(place((*f.pts)[static_cast<std::size_t>(i)])), to_im(place((*f.pts)[static_cast<std::size_t>(j)])),
                    f.colour, thick);
    for (const Vec2& p : *f.pts) draw->AddCircleFilled(to_im(place(p)), dot, f.colour);
    const ImVec2 el = to_im(place((*f.pts)[static_cast<std::size_t>(schema.frame_left())]));
    const ImVec2 er = to_im(place((*f.pts)[static_cast<std::size_t>(schema.frame_right())]));
    draw->AddLine(el, er, f.colour, thick);
    draw->AddCircle(to_im(place(f.frame.origin)), 5, f.colour, 0, 2.0f);
    if (c < 0.05) {
      const ImVec2 tagpos = to_im(place(f.frame.origin));
      teach::tag_centred(draw, ImVec2(tagpos.x, tagpos.y + 1.2f * static_cast<float>(base_disp * scale) + line_h), f.name, f.colour);
    }
  }
  draw->PopClipRect();
  {
    const ImVec2 l2 = ImGui::CalcTextSize("a copy at 0.6x size, turned 14 deg");
    const float ly = area_min.y + area_size.y - 2 * l2.y - 14;
    const ImVec2 t1 = teach::tag(draw, ImVec2(area_min.x + 4, ly), "this face (large dots)", faces[0].colour);
    teach::tag(draw, ImVec2(area_min.x + 4, ly + t1.y + 2), "a copy at 0.6x size, turned 14 deg", faces[1].colour);
  }
  // Stage titles: the one in progress lit; wrapped to the panel's width.
  const char* names[3] = {"1. rotate by -theta", "2. move origin to (0,0)", "3. divide by base"};
  const double prog[3] = {a, b, c};
  float tx = rmin.x + 10, ty = rmin.y + 6;
  for (int s = 0; s < 3; ++s) {
    const bool active = prog[s] > 0.0 && (s == 2 || prog[s + 1] == 0.0);
    const ImU32 col = prog[s] >= 1.0 ? IM_COL32(150, 230, 150, 255) : active ? IM_COL32(255, 230, 120, 255) : IM_COL32(140, 140, 150, 255);
    const float w = ImGui::CalcTextSize(names[s]).x + 8;
    if (tx + w > rmin.x + rsize.x - 4 && tx > rmin.x + 10) tx = rmin.x + 10, ty += line_h + 8;
    tx += teach::tag(draw, ImVec2(tx, ty), names[s], col).x + 8;
  }
  if (c >= 1.0) {
    const ImVec2 t1 = teach::tag(draw, ImVec2(rmin.x + 10, ty + line_h + 8), "both end on one frame, grid 1 base:", IM_COL32(230, 230, 230, 255));
    teach::tag(draw, ImVec2(rmin.x + 10, ty + line_h + 10 + t1.y), "eye corners at (-0.5, 1) and (0.5, 1)", IM_COL32(230, 230, 230, 255));
  }
}

}  // namespace mien::gui
