#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scene/JsonReader.h"

namespace pivot::app {

/// One step of a pivot-gui-script/1 file (see docs/gui.md, "Scripted headless mode").
struct ScriptAction {
  enum class Kind {
    Open,
    Press,
    Drag,
    Click,
    Set,
    Key,
    Wait,
    WaitPlanner,
    WaitMotion,
    WaitVideo,
    WaitSimulation,
    Snapshot,
    Save,
    Type,
    Expect
  };
  Kind kind = Kind::Wait;
  std::string where;  ///< "actions[3]", for messages
  std::string text;   ///< open/save: file; press/set: label; key: "ctrl+z"; snapshot: name; type
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  ///< floor, m
  bool pixels = false;  ///< drag: `from` and `to` are window pixels, not floor points
  double value = 0.0;   ///< set: the value; wait: frames; wait_planner: timeout, s
  Json expect;          ///< expect: the expectations object
};

struct Script {
  std::filesystem::path file;
  std::vector<ScriptAction> actions;
};

/// Reads a script; throws InputError "file: actions[i].field: problem".
Script loadScript(const std::filesystem::path& file);

/// A key chord such as "ctrl+shift+z", "space", "left", "delete", "q": the key's index in
/// ImGuiIO::KeysDown and the modifiers; nothing for a name it does not know.
struct KeyChord {
  int key = 0;
  bool ctrl = false, shift = false, alt = false;
};
std::optional<KeyChord> parseKeyChord(const std::string& text);

}  // namespace pivot::app
