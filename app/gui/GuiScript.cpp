#include "GuiScript.h"

#include <sstream>

#include "GuiKeys.h"
#include "scene/InputLimits.h"

namespace pivot::app {
namespace {

constexpr const char* kScriptFormat = "pivot-gui-script/1";

Eigen::Vector2d readPoint(const JsonReader& r) {
  r.expectArray(2);
  return {r.at(std::size_t{0}).number(), r.at(std::size_t{1}).number()};
}

}  // namespace

std::optional<KeyChord> parseKeyChord(const std::string& text) {
  KeyChord c;
  std::stringstream in(text);
  std::string part, last;
  std::vector<std::string> parts;
  while (std::getline(in, part, '+')) parts.push_back(part);
  if (parts.empty()) return std::nullopt;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (parts[i] == "ctrl")
      c.ctrl = true;
    else if (parts[i] == "shift")
      c.shift = true;
    else if (parts[i] == "alt")
      c.alt = true;
    else
      return std::nullopt;
  }
  last = parts.back();
  static const std::pair<const char*, int> named[] = {
      {"space", keys::kSpace},   {"left", keys::kLeft},   {"right", keys::kRight},
      {"up", keys::kUp},         {"down", keys::kDown},   {"delete", keys::kDelete},
      {"escape", keys::kEscape}, {"enter", keys::kEnter}, {"tab", keys::kTab},
      {"home", keys::kHome},     {"end", keys::kEnd},     {"backspace", keys::kBackspace},
      {"f1", keys::kF1}};
  for (const auto& [name, key] : named)
    if (last == name) c.key = key;
  if (c.key == 0 && last.size() == 1 && last[0] >= 'a' && last[0] <= 'z')
    c.key = 'A' + (last[0] - 'a');  // GLFW's letter keys are their capitals' codes
  if (c.key == 0) return std::nullopt;
  return c;
}

Script loadScript(const std::filesystem::path& file) {
  const Json doc = parseJsonFile(file);
  const JsonReader root(doc, file.string());
  root.expectObject();
  const std::string format = root.at("format").string();
  if (format != kScriptFormat)
    root.at("format").fail("unknown format \"" + format + "\", expected \"" + kScriptFormat + "\"");
  Script script;
  script.file = file;
  const JsonReader actions = root.at("actions");
  const std::size_t n = actions.expectArrayOfAtMost(limits::kScriptActions, "actions");
  for (std::size_t i = 0; i < n; ++i) {
    const JsonReader a = actions.at(i);
    a.expectObject();
    ScriptAction s;
    s.where = a.path();
    const std::string kind = a.at("do").string();
    if (kind == "open" || kind == "save") {
      s.kind = kind == "open" ? ScriptAction::Kind::Open : ScriptAction::Kind::Save;
      s.text = a.at("file").string();
    } else if (kind == "press") {
      s.kind = ScriptAction::Kind::Press;
      s.text = a.at("label").string();
    } else if (kind == "drag") {
      s.kind = ScriptAction::Kind::Drag;
      s.from = readPoint(a.at("from"));
      s.to = readPoint(a.at("to"));
      if (auto px = a.find("pixels")) s.pixels = px->boolean();
    } else if (kind == "click") {
      s.kind = ScriptAction::Kind::Click;
      s.from = s.to = readPoint(a.at("at"));
    } else if (kind == "set") {
      s.kind = ScriptAction::Kind::Set;
      s.text = a.at("label").string();
      s.value = a.at("value").number();
    } else if (kind == "type") {
      s.kind = ScriptAction::Kind::Type;
      s.text = a.at("text").string();
    } else if (kind == "key") {
      s.kind = ScriptAction::Kind::Key;
      s.text = a.at("key").string();
      if (!parseKeyChord(s.text))
        a.at("key").fail(
            "unknown key \"" + s.text +
            "\", expected e.g. \"ctrl+z\", \"space\", \"left\", \"delete\" or a letter");
    } else if (kind == "wait") {
      s.kind = ScriptAction::Kind::Wait;
      s.value = static_cast<double>(a.at("frames").integer());
      if (s.value < 0) a.at("frames").fail("must be >= 0");
    } else if (kind == "wait_planner" || kind == "wait_motion" || kind == "wait_video" ||
               kind == "wait_simulation") {
      s.kind = kind == "wait_planner"      ? ScriptAction::Kind::WaitPlanner
               : kind == "wait_motion"     ? ScriptAction::Kind::WaitMotion
               : kind == "wait_simulation" ? ScriptAction::Kind::WaitSimulation
                                           : ScriptAction::Kind::WaitVideo;
      s.value = a.find("timeout_s") ? a.at("timeout_s").positive() : 120.0;
    } else if (kind == "snapshot") {
      s.kind = ScriptAction::Kind::Snapshot;
      s.text = a.at("name").string();
      if (s.text.empty() || s.text.find_first_of("/\\") != std::string::npos)
        a.at("name").fail("must be a file name without folders");
    } else if (kind == "expect") {
      s.kind = ScriptAction::Kind::Expect;
      s.expect = a.value();
    } else {
      a.at("do").fail("unknown action \"" + kind +
                      "\", expected open, press, drag, click, set, type, key, wait, wait_planner, "
                      "wait_motion, wait_simulation, wait_video, snapshot, save or expect");
    }
    script.actions.push_back(std::move(s));
  }
  return script;
}

}  // namespace pivot::app
