#include "SceneHistory.h"

namespace pivot::app {

void SceneHistory::record(const Scene& before) {
  undo_.push_back(before);
  if (undo_.size() > kLimit) undo_.erase(undo_.begin());
  redo_.clear();
}

bool SceneHistory::undo(Scene& current) {
  if (undo_.empty()) return false;
  redo_.push_back(current);
  current = std::move(undo_.back());
  undo_.pop_back();
  return true;
}

bool SceneHistory::redo(Scene& current) {
  if (redo_.empty()) return false;
  undo_.push_back(current);
  current = std::move(redo_.back());
  redo_.pop_back();
  return true;
}

void SceneHistory::clear() {
  undo_.clear();
  redo_.clear();
}

}  // namespace pivot::app
