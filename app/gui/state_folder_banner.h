#pragma once
// The banner shown while the open face is kept in the state folder (its photo's folder
// is read-only): where the annotation and the autosave actually go.

#include "gui/app_state.h"
#include "gui/layout_report.h"

namespace mien::gui {

/// Draws nothing when the photo's folder is writable. Reports the text as "banner" in
/// the layout (--print-layout), so the GUI tests can see it.
void draw_state_folder_banner(const AppState& state, LayoutReport& layout);

}  // namespace mien::gui
