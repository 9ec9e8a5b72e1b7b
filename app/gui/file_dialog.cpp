#include "gui/file_dialog.h"

#include "gui/layout_report.h"

#include <algorithm>
#include <cstring>

#include <imgui.h>

namespace mien::gui {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool has_extension(const std::string& name, const std::vector<std::string>& exts) {
  if (exts.empty()) return true;
  const std::string l = lower(name);
  for (const auto& e : exts)
    if (l.size() >= e.size() && l.compare(l.size() - e.size(), e.size(), e) == 0) return true;
  return false;
}

void copy_text(char* dst, std::size_t n, const std::string& s) {
  std::strncpy(dst, s.c_str(), n - 1);
  dst[n - 1] = '\0';
}

}  // namespace

void FileDialog::open(std::string title, Mode mode, std::vector<std::string> extensions,
                      fs::path start_dir, Accept on_accept, std::string suggested) {
  title_ = std::move(title);
  mode_ = mode;
  extensions_ = std::move(extensions);
  std::error_code ec;
  if (start_dir.empty() || !fs::is_directory(start_dir, ec)) start_dir = fs::current_path(ec);
  dir_ = fs::absolute(start_dir, ec).lexically_normal();
  on_accept_ = std::move(on_accept);
  copy_text(name_, sizeof name_, suggested);
  visible_ = true;
  just_opened_ = true;
  error_.clear();
  refresh();
}

void FileDialog::refresh() {
  entries_.clear();
  copy_text(dir_text_, sizeof dir_text_, dir_.string());
  std::error_code ec;
  for (fs::directory_iterator it(dir_, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code ec2;
    const bool is_dir = it->is_directory(ec2);
    if (is_dir || (mode_ != Mode::folder && has_extension(name, extensions_)))
      entries_.push_back({name, is_dir});
  }
  if (ec) error_ = "cannot list " + dir_.string() + ": " + ec.message();
  std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
    if (a.directory != b.directory) return a.directory;
    return lower(a.name) < lower(b.name);
  });
}

void FileDialog::accept(const fs::path& p) {
  ImGui::CloseCurrentPopup();
  choose(p);
}

void FileDialog::choose(const fs::path& p) {
  visible_ = false;
  Accept accept = on_accept_;  // the callback may open the dialog again (the next save)
  if (accept) accept(p);
}

void FileDialog::draw(LayoutReport* layout) {
  if (!visible_) return;
  if (just_opened_) {
    ImGui::OpenPopup(title_.c_str());
    just_opened_ = false;
  }
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSize(ImVec2(std::min(720.0f, display.x - 40), std::min(520.0f, display.y - 40)),
                           ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  bool keep = true;
  if (!ImGui::BeginPopupModal(title_.c_str(), &keep)) {
    visible_ = keep && visible_;
    return;
  }
  if (layout) {
    layout->text("dialog.title", title_);
    layout->text("dialog.dir", dir_.string());
  }
  if (ImGui::Button("Up")) {
    dir_ = dir_.parent_path();
    refresh();
  }
  ImGui::SameLine();
  if (ImGui::Button("Home")) {
    if (const char* home = std::getenv("HOME")) dir_ = home;
    refresh();
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputText("##dir", dir_text_, sizeof dir_text_, ImGuiInputTextFlags_EnterReturnsTrue)) {
    std::error_code ec;
    if (fs::is_directory(dir_text_, ec)) {
      dir_ = fs::path(dir_text_).lexically_normal();
      error_.clear();
      refresh();
    } else {
      error_ = std::string("not a folder: ") + dir_text_;
    }
  }
  const float footer = ImGui::GetFrameHeightWithSpacing() * 2.5f;
  if (ImGui::BeginChild("entries", ImVec2(0, -footer), true)) {
    for (const Entry& e : entries_) {
      const std::string label = (e.directory ? "[dir] " : "      ") + e.name;
      const bool selected = !e.directory && e.name == name_;
      const bool picked = ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick);
      if (layout) layout->item("dialog.entry." + e.name);
      // A double click over the entry, whether or not the Selectable saw it as one: in
      // slow frames its second press can come while the entry is still active from the
      // first, and only the event-timed double click (click_counter.h) tells it.
      const bool opened = ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
      if (picked || opened) {
        if (e.directory) {
          if (opened || mode_ == Mode::folder) {
            dir_ /= e.name;
            refresh();
            break;
          }
        } else {
          copy_text(name_, sizeof name_, e.name);
          if (opened) {
            accept(dir_ / e.name);
            ImGui::EndChild();
            ImGui::EndPopup();
            return;
          }
        }
      }
    }
  }
  ImGui::EndChild();
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", error_.c_str());
  bool ok = false;
  if (mode_ != Mode::folder) {
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 160);
    ok = ImGui::InputText("##name", name_, sizeof name_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (layout) {
      layout->item("dialog.name");
      layout->text("dialog.name", name_);
    }
    ImGui::SameLine();
  }
  ok |= ImGui::Button(mode_ == Mode::save ? "Save" : (mode_ == Mode::folder ? "Choose" : "Open"), ImVec2(70, 0));
  if (layout) layout->item("dialog.ok");
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel", ImVec2(70, 0));
  if (layout) layout->item("dialog.cancel");
  if (cancel || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    visible_ = false;
    ImGui::CloseCurrentPopup();
  } else if (ok) {
    if (mode_ == Mode::folder) {
      accept(dir_);
    } else if (name_[0] != '\0') {
      fs::path p = fs::path(name_).is_absolute() ? fs::path(name_) : dir_ / name_;
      std::error_code ec;
      if (mode_ == Mode::open && !fs::exists(p, ec)) error_ = "no such file: " + p.string();
      else accept(p);
    }
  }
  if (!keep) visible_ = false;
  ImGui::EndPopup();
}

}  // namespace mien::gui
