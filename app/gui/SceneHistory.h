#pragma once

#include <cstddef>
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

 private:
  static constexpr std::size_t kLimit = 200;
  std::vector<Scene> undo_, redo_;
};

}  // namespace pivot::app
