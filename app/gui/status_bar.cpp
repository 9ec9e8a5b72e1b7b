#include "gui/status_bar.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "gui/app.h"
#include "gui/queue_panel.h"
#include "gui/text_fit.h"

namespace mien::gui {
namespace {

/// The averages "while warping" describe a drag or an animation; two seconds after the
/// last warped frame they describe nothing on screen any more and are not shown.
constexpr double kWarpStatsFresh = 2.0;

}  // namespace

std::string status_statistics(const App& app) {
  const AppState& s = app.state;
  const FrameStats& st = s.stats;
  char text[200];
  std::string out;
  if (s.view == View::annotate && s.face.has_image()) {
    std::snprintf(text, sizeof text, "points %zu/%zu  |  ", s.edit.points.size(), s.schema->size());
    out += text;
  }
  std::snprintf(text, sizeof text, "frame %.1f ms", st.cost_ms);
  out += text;
  const bool warping = st.last_warp_time >= 0.0 && app.now - st.last_warp_time <= kWarpStatsFresh;
  if (warping && st.avg_cost_ms > 0.0) {
    std::snprintf(text, sizeof text, " (while warping: avg %.1f, max %.1f)  model+warp %.1f ms", st.avg_cost_ms,
                  st.max_cost_ms, st.warp_ms);
    out += text;
  }
  return out;
}

void draw_status_bar(App& app) {
  ImGui::Separator();
  if (draw_job_bar(app)) return;  // a running job's progress and Cancel take the bar (queue_panel.h)
  const std::string right = status_statistics(app);
  const ImGuiStyle& style = ImGui::GetStyle();
  const float right_w = ImGui::CalcTextSize(right.c_str()).x;
  const float line_start = ImGui::GetCursorPosX();
  const float right_x = std::max(line_start, ImGui::GetWindowContentRegionMax().x - right_w);
  const float room = right_x - line_start - 2.0f * style.ItemSpacing.x;
  const std::string left = elide_to_width(app.state.messages.status, room, [](std::string_view t) {
    return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x;
  });
  ImGui::TextUnformatted(left.c_str());
  app.layout.item("status.message");
  ImGui::SameLine(right_x);
  ImGui::TextDisabled("%s", right.c_str());
  app.layout.item("status.statistics");
  app.layout.text("status.shown", left);
  app.layout.text("status.statistics", right);
}

}  // namespace mien::gui
