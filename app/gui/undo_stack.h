#pragma once
// Snapshot undo. The editable state is small (30 points, 6 sliders, a training set's
// labels), so each step stores the whole state before the edit: no per-command
// inverse to get wrong, and undo after any edit restores exactly what was there.

#include <string>
#include <utility>
#include <vector>

namespace mien::gui {

template <class State>
class UndoStack {
 public:
  /// Records `before` (the state just before an edit named `label`); clears redo.
  void push(State before, std::string label) {
    undo_.push_back({std::move(before), std::move(label)});
    redo_.clear();
    if (undo_.size() > kLimit) undo_.erase(undo_.begin());
  }
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  const std::string& undo_label() const { return undo_.back().label; }
  const std::string& redo_label() const { return redo_.back().label; }

  /// Swaps `current` with the last recorded state; returns false when there is none.
  bool undo(State& current) { return step(undo_, redo_, current); }
  bool redo(State& current) { return step(redo_, undo_, current); }
  void clear() { undo_.clear(); redo_.clear(); }
  std::size_t size() const { return undo_.size(); }

 private:
  struct Entry {
    State state;
    std::string label;
  };
  static bool step(std::vector<Entry>& from, std::vector<Entry>& to, State& current) {
    if (from.empty()) return false;
    Entry e = std::move(from.back());
    from.pop_back();
    to.push_back({std::move(current), e.label});
    current = std::move(e.state);
    return true;
  }
  static constexpr std::size_t kLimit = 500;
  std::vector<Entry> undo_;
  std::vector<Entry> redo_;
};

}  // namespace mien::gui
