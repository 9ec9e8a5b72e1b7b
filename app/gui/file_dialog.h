#pragma once
// An ImGui file browser (no native dialogs: they need a desktop portal and cannot be
// driven under Xvfb). One instance, opened by commands, drawn every frame.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mien::gui {

class LayoutReport;

class FileDialog {
 public:
  enum class Mode { open, save, folder };
  using Accept = std::function<void(const std::filesystem::path&)>;

  /// Opens the dialog. `extensions` filter the listing (".png", ".json"; empty = all);
  /// `suggested` is the file name pre-filled in save mode.
  void open(std::string title, Mode mode, std::vector<std::string> extensions,
            std::filesystem::path start_dir, Accept on_accept, std::string suggested = {});
  /// Draws the dialog when open; with `layout`, reports its title (text "dialog.title"),
  /// the folder shown ("dialog.dir"), the file name field and the buttons (items
  /// "dialog.name", "dialog.ok", "dialog.cancel") for the GUI tests.
  void draw(LayoutReport* layout = nullptr);
  bool is_open() const { return visible_; }
  /// What the dialog's own buttons do, without drawing (headless tests): accept `p`, or close.
  void choose(const std::filesystem::path& p);
  void cancel() { visible_ = false; }

 private:
  void refresh();
  void accept(const std::filesystem::path& p);

  struct Entry {
    std::string name;
    bool directory = false;
  };
  bool visible_ = false;
  bool just_opened_ = false;
  std::string title_;
  Mode mode_ = Mode::open;
  std::vector<std::string> extensions_;
  std::filesystem::path dir_;
  std::vector<Entry> entries_;
  std::string error_;
  char name_[512] = {};
  char dir_text_[1024] = {};
  Accept on_accept_;
};

}  // namespace mien::gui
