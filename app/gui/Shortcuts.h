#pragma once

#include <span>

namespace pivot::app {

/// One key or mouse action of the GUI: the F1 overlay and `pivot gui --shortcuts` list them,
/// and docs/gui.md must too (a test checks each one is there).
struct Shortcut {
  const char* input;  ///< e.g. "Ctrl+Z", "right drag"
  const char* where;  ///< the tab or view it works in
  const char* what;
};

std::span<const Shortcut> guiShortcuts();

}  // namespace pivot::app
