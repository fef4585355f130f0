#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene/Scene.h"

namespace pivot::app {

/// Undo and redo for scene edits: every finished edit records the scene as it was before, so
/// undo brings it back whole (scenes are small; a snapshot is simpler than inverse operations
/// and cannot drift from what was saved).
class SceneHistory {
 public:
  /// Records `before`, the scene as it stood before an edit; clears what could be redone.
  void record(const Scene& before);
  /// Swaps `current` with the state before the latest edit; false when there is none.
  bool undo(Scene& current);
  bool redo(Scene& current);
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  void clear();
  /// Names the scene as it stands: every edit gives a new stamp, undo and redo bring back the
  /// stamp of the state they return to. Equal stamps, equal scenes (what "unsaved" compares).
  std::uint64_t stamp() const { return stamp_; }

 private:
  struct State {
    Scene scene;
    std::uint64_t stamp = 0;
  };
  static constexpr std::size_t kLimit = 200;
  std::vector<State> undo_, redo_;
  std::uint64_t stamp_ = 0, next_ = 1;
};

}  // namespace pivot::app
