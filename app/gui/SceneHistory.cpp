#include "SceneHistory.h"

namespace pivot::app {

void SceneHistory::record(const Scene& before) {
  undo_.push_back({before, stamp_});
  if (undo_.size() > kLimit) undo_.erase(undo_.begin());
  redo_.clear();
  stamp_ = next_++;
}

bool SceneHistory::undo(Scene& current) {
  if (undo_.empty()) return false;
  redo_.push_back({current, stamp_});
  current = std::move(undo_.back().scene);
  stamp_ = undo_.back().stamp;
  undo_.pop_back();
  return true;
}

bool SceneHistory::redo(Scene& current) {
  if (redo_.empty()) return false;
  undo_.push_back({current, stamp_});
  current = std::move(redo_.back().scene);
  stamp_ = redo_.back().stamp;
  redo_.pop_back();
  return true;
}

void SceneHistory::clear() {
  undo_.clear();
  redo_.clear();
  stamp_ = next_++;
}

}  // namespace pivot::app
