#include "Shortcuts.h"

namespace pivot::app {

namespace {

// In the order the overlay shows them; GuiApp::shortcuts() and viewportInput() act on them.
constexpr Shortcut kShortcuts[] = {
    {"F1", "anywhere", "show or hide this list"},
    {"Ctrl+O", "anywhere", "open a scene (asks first when there are unsaved edits)"},
    {"Ctrl+S", "anywhere", "save the scene"},
    {"Ctrl+Z", "anywhere", "undo an edit"},
    {"Ctrl+Shift+Z, Ctrl+Y", "anywhere", "redo"},
    {"F", "anywhere", "show or hide the obstacles' footprints"},
    {"left drag", "Scene", "move the obstacle or box under the mouse"},
    {"left drag on a corner", "Scene, selection", "resize it"},
    {"left drag on the round handle", "Scene", "turn the selection"},
    {"Q, E while dragging", "Scene", "turn the dragged object"},
    {"Delete", "Scene, obstacle selected", "delete it"},
    {"Ctrl+D", "Scene, obstacle selected", "duplicate it"},
    {"Left, Right (held: repeat)", "Debug", "one trace event back or forward"},
    {"click a node", "Debug", "pick it: its pose, kind, component and edges in the panel"},
    {"Space", "Playback", "play or pause"},
    {"wheel", "viewport", "zoom about the mouse (perspective: nearer, farther)"},
    {"wheel over the timeline", "Debug", "zoom the timeline about the mouse"},
    {"click or drag on the timeline", "Debug", "go to the event there"},
    {"right or middle drag", "viewport", "pan (perspective: orbit)"},
    {"left drag on its right edge", "left panel", "make it wider or narrower"},
    {"Enter", "file browser, Save As field", "choose the file named (save there)"},
    {"Escape", "file browser", "give up: nothing is opened or written"},
    {"double click a file", "file browser", "choose it"},
};

}  // namespace

std::span<const Shortcut> guiShortcuts() {
  return kShortcuts;
}

}  // namespace pivot::app
