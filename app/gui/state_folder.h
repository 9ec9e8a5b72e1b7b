#pragma once
// Where the app keeps a face's annotation and autosave when the photo's folder is
// read-only (a dataset on a read-only mount, a shared folder): the user's state folder,
// $XDG_STATE_HOME/mien (default ~/.local/state/mien), one subfolder per photo folder so
// that two "face.png" from different folders never share a file. The app shows a
// banner while a face is kept there (a status-bar line is too easy to miss).

#include <filesystem>

namespace mien::gui {

/// $XDG_STATE_HOME/mien, else $HOME/.local/state/mien; empty when neither is set.
std::filesystem::path state_folder();

/// True when files can be created in `dir` (it exists, is writable and searchable).
bool folder_writable(const std::filesystem::path& dir);

/// `file` itself when its folder is writable; otherwise the same name in the state
/// folder's subfolder for that folder (created on first use).
std::filesystem::path writable_place_for(const std::filesystem::path& file);

/// True when writable_place_for(file) moved it into the state folder.
bool kept_in_state_folder(const std::filesystem::path& file);

}  // namespace mien::gui
