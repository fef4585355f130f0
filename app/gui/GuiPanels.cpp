// The GUI's panels: menu, left panel (scene, planner, debugger, playback, statistics), the
// bottom bar (trace timeline or playback), and the questions asked before losing edits.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "EditGeometry.h"
#include "GuiApp.h"
#include "GuiKeys.h"
#include "PlannerOptions.h"
#include "Shortcuts.h"
#include "collision/Assembly.h"
#include "render/Palette.h"
#include "scene/SceneJson.h"

namespace pivot::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string poseText(const Pose2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.1f deg)", p.x, p.y, p.yaw / kDeg);
  return buf;
}

ImVec4 colour(render::Rgba c) {
  return {c.r, c.g, c.b, c.a};
}

// Widgets that edit the scene: remember it when one is grabbed, record one undo step when it is
// let go after a change.
struct SceneWidget {
  GuiApp& app;
  std::optional<Scene>& before;
  bool setting = false;  ///< a planner setting of the scene: the plan stays current
  void track() {
    if (ImGui::IsItemActivated()) before = app.state().scene;
    if (ImGui::IsItemDeactivatedAfterEdit() && before) {
      setting ? app.settingEdited(*before) : app.edited(*before);
      before.reset();
    }
  }
};

// What the widget just drawn means, shown while the mouse rests on it.
void hint(const char* text) {
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", text);
}

// One field per setting of a table, its doc and range in the tooltip; a value outside its
// range is not taken.
template <class S>
void settingFields(std::span<const Setting<S>> table, S& s) {
  for (const Setting<S>& setting : table) {
    const std::string label = *setting.unit ? std::string(setting.name) + " (" + setting.unit + ")"
                                            : std::string(setting.name);
    double value = setting.get(s);
    bool changed = false;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.45f);  // room for the names
    if (setting.isInteger()) {
      int v = static_cast<int>(value);
      changed = ImGui::InputInt(label.c_str(), &v);
      value = v;
    } else {
      changed = ImGui::InputDouble(label.c_str(), &value, 0.0, 0.0, "%g");
    }
    if (changed) setting.set(s, value);
    hint((std::string(setting.doc) + "; in " + setting.range()).c_str());
  }
}

// A checkbox that shows or hides one layer.
void layerBox(render::LayerSet& layers, const char* label, render::Layer l) {
  bool on = layers.has(l);
  if (ImGui::Checkbox(label, &on)) layers.set(l, on);
}

// Coloured text that wraps at the panel's edge instead of running off it.
void colouredWrapped(const ImVec4& c, const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, c);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

}  // namespace

bool recordedButton(const char* label, std::map<std::string, WidgetRect>& widgets) {
  const bool pressed = ImGui::Button(label);
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  widgets[label] = {a.x, a.y, b.x, b.y};
  return pressed;
}

bool GuiApp::button(const char* label) {
  return recordedButton(label, state_.widgets);
}

bool GuiApp::sliderInt(const char* label, int& value, int lo, int hi) {
  bool changed = false;
  if (auto it = state_.scriptedValues.find(label); it != state_.scriptedValues.end()) {
    value = std::clamp(static_cast<int>(std::lround(it->second)), lo, hi);
    state_.scriptedValues.erase(it);
    changed = true;
  }
  changed = ImGui::SliderInt(label, &value, lo, hi) || changed;
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  state_.widgets[label] = {a.x, a.y, b.x, b.y};
  return changed;
}

bool GuiApp::sliderDouble(const char* label, double& value, double lo, double hi,
                          const char* format) {
  bool changed = false;
  if (auto it = state_.scriptedValues.find(label); it != state_.scriptedValues.end()) {
    value = std::clamp(it->second, lo, hi);
    state_.scriptedValues.erase(it);
    changed = true;
  }
  changed = ImGui::SliderScalar(label, ImGuiDataType_Double, &value, &lo, &hi, format) || changed;
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  state_.widgets[label] = {a.x, a.y, b.x, b.y};
  return changed;
}

void GuiApp::buildUi(double dt) {
  state_.widgets.clear();
  takePlannerResult();
  takeMotionResult();
  takeSimulationResult();
  takeVideoResult();
  if (state_.playing && state_.plan) {
    const double duration = playbackDuration();
    state_.time += dt * state_.speed;
    if (state_.time > duration) {
      state_.time = state_.loop ? std::fmod(state_.time, std::max(duration, 1e-9)) : duration;
      state_.playing = state_.loop;
    }
  }
  menuBar();
  leftPanel();
  bottomBar();
  helpOverlay();
  modals();
  shortcuts();
  viewportInput();
}

void GuiApp::shortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (pressed(keys::kF1)) state_.showHelp = !state_.showHelp;
  if (ctrl && pressed(keys::kZ)) shift ? redo() : undo();
  if (ctrl && pressed(keys::kY)) redo();
  if (ctrl && pressed(keys::kS)) {
    if (state_.path.empty())
      state_.status = "save: the scene has no file yet; type one beside Save As";
    else
      save();
  }
  if (ctrl && pressed(keys::kO)) state_.openRequested = std::filesystem::path();
  if (!ctrl && pressed(keys::kF))
    state_.layers.set(render::Layer::Footprints, !state_.layers.has(render::Layer::Footprints));
  if (state_.mode == GuiMode::Edit && state_.selection.kind == Selection::Kind::Obstacle) {
    if (pressed(keys::kDelete)) {
      const Scene before = state_.scene;
      state_.scene.obstacles.erase(state_.scene.obstacles.begin() + state_.selection.index);
      state_.selection = {};
      edited(before);
    } else if (ctrl && pressed(keys::kD)) {
      const Scene before = state_.scene;
      Obstacle copy = state_.scene.obstacles[static_cast<std::size_t>(state_.selection.index)];
      copy.name += "_copy";
      Pose2 p = selectionPose(state_.scene, state_.selection);
      state_.scene.obstacles.push_back(copy);
      state_.selection = {Selection::Kind::Obstacle,
                          static_cast<int>(state_.scene.obstacles.size()) - 1};
      p.x += 0.3;
      p.y += 0.3;
      setSelectionPose(state_.scene, state_.selection, p);
      edited(before);
    }
  }
  if (state_.mode == GuiMode::Debug && state_.cursor) {
    if (pressed(keys::kRight) || (ImGui::IsKeyPressed(keys::kRight, true) && !ctrl))
      seek(state_.cursor->count() + 1);
    if (pressed(keys::kLeft) || (ImGui::IsKeyPressed(keys::kLeft, true) && !ctrl))
      if (state_.cursor->count() > 0) seek(state_.cursor->count() - 1);
  }
  if (state_.mode == GuiMode::Playback && pressed(keys::kSpace) && state_.plan)
    state_.playing = !state_.playing;
}

void GuiApp::menuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) state_.openRequested = std::filesystem::path();
    if (ImGui::BeginMenu("Open Recent", !state_.recent.empty())) {
      for (const std::filesystem::path& f : state_.recent)
        if (ImGui::MenuItem(f.string().c_str())) state_.openRequested = f;
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S", false, !state_.path.empty())) save();
    if (ImGui::MenuItem("Save As...")) choose(GuiState::Choice::SaveAs);
    ImGui::Separator();
    if (ImGui::MenuItem("Export plan...", nullptr, false, state_.plan.has_value()))
      choose(GuiState::Choice::ExportPlan);
    if (ImGui::MenuItem("Export trace...", nullptr, false, !state_.events.empty()))
      choose(GuiState::Choice::ExportTrace);
    if (ImGui::MenuItem("Export motion...", nullptr, false, currentMotion() != nullptr))
      choose(GuiState::Choice::ExportMotion);
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot")) state_.screenshotRequested = true;
    if (ImGui::MenuItem("Screenshot folder...")) choose(GuiState::Choice::ScreenshotFolder);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) state_.quitRequested = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, state_.history.canUndo())) undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, state_.history.canRedo())) redo();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Top", nullptr, !state_.perspective)) state_.perspective = false;
    if (ImGui::MenuItem("Perspective", nullptr, state_.perspective)) state_.perspective = true;
    if (ImGui::MenuItem("Frame the scene")) state_.framed = false;
    ImGui::Separator();
    // What planning sees of each obstacle: the outlines of its footprint.
    bool footprints = state_.layers.has(render::Layer::Footprints);
    if (ImGui::MenuItem("Footprints", "F", footprints))
      state_.layers.set(render::Layer::Footprints, !footprints);
    ImGui::EndMenu();
  }
  // The file name, not the whole path: the bar stays short and a snapshot does not depend on
  // where the checkout lives. Hovering shows the whole path.
  const std::string title =
      (state_.path.empty() ? state_.scene.name : state_.path.filename().string()) +
      (state_.dirty ? " *" : "");
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 16);
  ImGui::TextUnformatted(title.c_str());
  if (!state_.path.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", state_.path.c_str());
  ImGui::EndMainMenuBar();
}

void GuiApp::leftPanel() {
  const ImGuiIO& io = ImGui::GetIO();
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos({0, top});
  // The width is the user's (dragging the right edge), the height the window's.
  const float widest = std::max(kGuiPanelMinWidth, 0.6f * io.DisplaySize.x);
  ImGui::SetNextWindowSizeConstraints({kGuiPanelMinWidth, io.DisplaySize.y - top},
                                      {widest, io.DisplaySize.y - top});
  ImGui::SetNextWindowSize(
      {std::clamp(state_.panelWidth, kGuiPanelMinWidth, widest), io.DisplaySize.y - top});
  ImGui::Begin("Pivot", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar);
  if (const float width = ImGui::GetWindowWidth(); width != state_.panelWidth) {
    state_.panelWidth = width;
    state_.framed = false;  // the viewport's free space changed: frame the scene in it again
  }
  // Fields leave room for the longest label beside them, which ImGui would otherwise clip.
  const float labels =
      ImGui::CalcTextSize("turning radius (m)").x + 2.0f * ImGui::GetStyle().ItemInnerSpacing.x;
  ImGui::PushItemWidth(-labels);
  if (ImGui::BeginTabBar("modes")) {
    const std::pair<const char*, GuiMode> tabs[] = {{"Scene", GuiMode::Edit},
                                                    {"Plan", GuiMode::Plan},
                                                    {"Debug", GuiMode::Debug},
                                                    {"Playback", GuiMode::Playback},
                                                    {"Stats", GuiMode::Stats}};
    for (const auto& [name, mode] : tabs) {
      const bool open = ImGui::BeginTabItem(name);
      const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
      state_.widgets[name] = {a.x, a.y, b.x, b.y};
      if (!open) continue;
      state_.mode = mode;
      switch (mode) {
        case GuiMode::Edit:
          scenePanel();
          break;
        case GuiMode::Plan:
          plannerPanel();
          break;
        case GuiMode::Debug:
          debuggerPanel();
          break;
        case GuiMode::Playback:
          playbackPanel();
          break;
        case GuiMode::Stats:
          statsPanel();
          break;
      }
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::PopItemWidth();
  ImGui::Separator();
  if (!state_.status.empty()) ImGui::TextWrapped("%s", state_.status.c_str());
  ImGui::End();
}

void GuiApp::scenePanel() {
  Scene& s = state_.scene;
  SceneWidget w{*this, panelEditBefore_};
  // Saving and undoing first: the fields of a selection below never move them.
  ImGui::SetNextItemWidth(-125);
  // Enter in the field saves there, as the button does.
  if (ImGui::InputText("##saveas", state_.saveAs.data(), state_.saveAs.size(),
                       ImGuiInputTextFlags_EnterReturnsTrue))
    save(std::filesystem::path(state_.saveAs.data()));
  ImGui::SameLine();
  if (button("Save As")) save(std::filesystem::path(state_.saveAs.data()));
  ImGui::SameLine();
  if (button("...")) choose(GuiState::Choice::SaveAs);
  hint("choose the file in a browser");
  if (button("Save")) {
    if (state_.path.empty())
      state_.status = "save: the scene has no file yet; use Save As";
    else
      save();
  }
  ImGui::SameLine();
  if (button("Undo")) undo();
  ImGui::SameLine();
  if (button("Redo")) redo();
  ImGui::Separator();
  if (button("Add box")) {
    const Scene before = s;
    Obstacle o;
    o.name = "box_" + std::to_string(s.obstacles.size() + 1);
    const Eigen::Vector2d c =
        floorAt(state_.panelWidth + (ImGui::GetIO().DisplaySize.x - state_.panelWidth) / 2,
                ImGui::GetIO().DisplaySize.y / 2);
    o.shape = BoxObstacle{c.x(), c.y(), 1.0, 0.2, 0.0, 1.0};
    s.obstacles.push_back(o);
    state_.selection = {Selection::Kind::Obstacle, static_cast<int>(s.obstacles.size()) - 1};
    edited(before);
  }
  ImGui::SameLine();
  static char meshFile[256] = "assets/meshes/column.obj";
  if (button("Add mesh")) {
    const Scene before = s;
    Obstacle o;
    o.name = "mesh_" + std::to_string(s.obstacles.size() + 1);
    MeshObstacle m;
    m.file = meshFile;
    if (const auto found = resolveScenePath(s, m.file)) m.resolved = *found;
    const Eigen::Vector2d c =
        floorAt(state_.panelWidth + (ImGui::GetIO().DisplaySize.x - state_.panelWidth) / 2,
                ImGui::GetIO().DisplaySize.y / 2);
    m.pose = {c.x(), c.y(), 0.0};
    o.shape = m;
    s.obstacles.push_back(o);
    state_.selection = {Selection::Kind::Obstacle, static_cast<int>(s.obstacles.size()) - 1};
    edited(before);
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##mesh", meshFile, sizeof meshFile);

  // The object list: click to select.
  if (ImGui::BeginListBox("##objects", {-1, 150})) {
    auto item = [&](const std::string& label, Selection sel) {
      if (ImGui::Selectable(label.c_str(), state_.selection == sel)) state_.selection = sel;
      // A long name is cut at the list's edge: the whole of it on hover.
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s", label.substr(0, label.find("##")).c_str());
    };
    item("box at start", {Selection::Kind::Start, -1});
    item("box at goal", {Selection::Kind::Goal, -1});
    for (int i = 0; i < static_cast<int>(s.obstacles.size()); ++i)
      item(s.obstacles[static_cast<std::size_t>(i)].name + "##" + std::to_string(i),
           {Selection::Kind::Obstacle, i});
    ImGui::EndListBox();
  }
  obstaclePanel();

  if (ImGui::CollapsingHeader("Room, box and robot")) {
    double bounds[4] = {s.bounds.xmin, s.bounds.ymin, s.bounds.xmax, s.bounds.ymax};
    if (ImGui::DragScalarN("bounds", ImGuiDataType_Double, bounds, 4, 0.05f)) {
      s.bounds = {bounds[0], bounds[1], std::max(bounds[2], bounds[0] + 0.5),
                  std::max(bounds[3], bounds[1] + 0.5)};
      ++state_.version;
      afterChange();
    }
    hint("the room: xmin, ymin, xmax, ymax (m); planning keeps everything inside it");
    w.track();
    double size[3] = {s.object_sx, s.object_sy, s.object_sz};
    const double minSide = 0.05;
    if (ImGui::DragScalarN("box size", ImGuiDataType_Double, size, 3, 0.01f, &minSide)) {
      s.object_sx = std::max(size[0], minSide);
      s.object_sy = std::max(size[1], minSide);
      s.object_sz = std::max(size[2], minSide);
      ++state_.version;
      afterChange();
    }
    hint("the box's sides along its x and y, and its height (m)");
    w.track();
    double foot[2] = {s.robot.depth, s.robot.width};
    if (ImGui::DragScalarN("robot footprint", ImGuiDataType_Double, foot, 2, 0.01f, &minSide)) {
      s.robot.depth = std::max(foot[0], minSide);
      s.robot.width = std::max(foot[1], minSide);
      ++state_.version;
      afterChange();
    }
    hint("the robot's rectangle on the floor: depth along its heading, width across (m)");
    w.track();
    const double zero = 0.0;
    if (ImGui::DragScalar("grasp gap", ImGuiDataType_Double, &s.robot.grasp_gap, 0.005f, &zero)) {
      s.robot.grasp_gap = std::max(s.robot.grasp_gap, 0.0);
      ++state_.version;
      afterChange();
    }
    hint("between the footprint's front edge and the face it grasps (m)");
    w.track();
  }
  // What is wrong with the scene, as `pivot check` says it.
  for (const SceneProblem& p : state_.problems)
    colouredWrapped(p.error ? ImVec4(0.9f, 0.2f, 0.2f, 1) : ImVec4(0.8f, 0.6f, 0.1f, 1),
                    p.path + ": " + p.message);
  if (!state_.worldError.empty()) colouredWrapped({0.9f, 0.2f, 0.2f, 1}, state_.worldError);
}

void GuiApp::obstaclePanel() {
  Scene& s = state_.scene;
  SceneWidget w{*this, panelEditBefore_};
  const Selection sel = state_.selection;
  if (sel.kind == Selection::Kind::None) {
    ImGui::TextDisabled("click an object to edit it");
    return;
  }
  Pose2 p = selectionPose(s, sel);
  double xy[2] = {p.x, p.y};
  double yawDeg = p.yaw / kDeg;
  bool changed = false;
  if (sel.kind == Selection::Kind::Obstacle) {
    Obstacle& o = s.obstacles[static_cast<std::size_t>(sel.index)];
    char name[128];
    std::snprintf(name, sizeof name, "%s", o.name.c_str());
    if (ImGui::InputText("name", name, sizeof name)) o.name = name;
    w.track();
  }
  changed |= ImGui::DragScalarN("x, y", ImGuiDataType_Double, xy, 2, 0.01f);
  w.track();
  changed |= ImGui::DragScalar("yaw (deg)", ImGuiDataType_Double, &yawDeg, 0.5f);
  w.track();
  if (changed) {
    setSelectionPose(s, sel, {xy[0], xy[1], wrapAngle(yawDeg * kDeg)});
    ++state_.version;
    afterChange();
  }
  if (sel.kind == Selection::Kind::Obstacle) {
    Obstacle& o = s.obstacles[static_cast<std::size_t>(sel.index)];
    if (auto* b = std::get_if<BoxObstacle>(&o.shape)) {
      double size[3] = {b->sx, b->sy, b->height};
      const double minSide = 0.02;
      if (ImGui::DragScalarN("size, height", ImGuiDataType_Double, size, 3, 0.01f, &minSide)) {
        b->sx = std::max(size[0], minSide);
        b->sy = std::max(size[1], minSide);
        b->height = std::max(size[2], minSide);
        ++state_.version;
        afterChange();
      }
      w.track();
    } else {
      auto& m = std::get<MeshObstacle>(o.shape);
      ImGui::TextWrapped("mesh %s", m.file.c_str());
      const double minScale = 0.01;
      if (ImGui::DragScalar("scale", ImGuiDataType_Double, &m.scale, 0.01f, &minScale)) {
        m.scale = std::max(m.scale, minScale);
        ++state_.version;
        afterChange();
      }
      w.track();
    }
    if (button("Duplicate")) {
      const Scene before = s;
      Obstacle copy = o;
      copy.name += "_copy";
      s.obstacles.push_back(copy);
      state_.selection = {Selection::Kind::Obstacle, static_cast<int>(s.obstacles.size()) - 1};
      Pose2 q = selectionPose(s, state_.selection);
      setSelectionPose(s, state_.selection, {q.x + 0.3, q.y + 0.3, q.yaw});
      edited(before);
      return;
    }
    ImGui::SameLine();
    if (button("Delete")) {
      const Scene before = s;
      s.obstacles.erase(s.obstacles.begin() + sel.index);
      state_.selection = {};
      edited(before);
      return;
    }
  } else {
    // The box and its grasps: say what collides, in words.
    const std::string key = sel.kind == Selection::Kind::Start ? "start" : "goal";
    bool clear = true;
    for (const SceneProblem& pr : state_.problems)
      if (pr.path == key) {
        colouredWrapped({0.9f, 0.2f, 0.2f, 1}, pr.message);
        clear = false;
      }
    if (clear) ImGui::TextColored({0.2f, 0.6f, 0.2f, 1}, "the box is free here");
    // Each grasp's robot, free or not, and what it hits (outlined green or red in the view).
    if (state_.world)
      for (int g = 0; g < static_cast<int>(s.grasps.size()); ++g) {
        const auto hits = state_.world->obstaclesHit(holdingRobotAssembly(s, g), p);
        if (hits.empty()) {
          ImGui::Text("grasp %d: the robot is free", g);
          continue;
        }
        std::string names;
        for (const std::string& h : hits) names += (names.empty() ? "" : ", ") + h;
        colouredWrapped({0.9f, 0.2f, 0.2f, 1},
                        "grasp " + std::to_string(g) + ": the robot hits " + names);
      }
  }
}

void GuiApp::plannerPanel() {
  Scene& s = state_.scene;
  SceneWidget w{*this, panelEditBefore_};
  RegraspSettings& settings = state_.settings;
  if (ImGui::BeginCombo("method", methodName(settings.method))) {
    for (const MethodInfo& m : plannerMethods()) {
      if (ImGui::Selectable(m.name, m.method == settings.method)) settings.method = m.method;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", m.description);
    }
    ImGui::EndCombo();
  }
  if (settings.method == PlannerMethod::Full && ImGui::TreeNode("additions")) {
    // Each addition of the full method to the paper's, on or off alone.
    for (const AdditionInfo& a : plannerAdditions()) {
      const std::size_t bit = static_cast<std::size_t>(a.addition);
      bool on = !settings.without.test(bit);
      if (ImGui::Checkbox(a.name, &on)) settings.without.set(bit, !on);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", a.description);
    }
    ImGui::TreePop();
  }
  // Seed and time limit are the scene's (its planner section): edits are marked, undone, saved.
  SceneWidget setting{*this, panelEditBefore_, true};
  ImGui::InputScalar("seed", ImGuiDataType_U64, &s.planner.seed);
  hint("the random seed: the same scene and seed give the same trace and plan");
  setting.track();
  const double limit = s.planner.time_limit_s;
  if (sliderDouble("time limit (s)", s.planner.time_limit_s, 1.0, 300.0, "%.0f") &&
      !ImGui::IsItemActive() && !ImGui::IsItemDeactivatedAfterEdit()) {
    Scene before = s;  // set by a script in one step, not dragged
    before.planner.time_limit_s = limit;
    settingEdited(before);
  }
  hint("a run that has not solved by then stops and says so (s)");
  setting.track();
  const double minRadius = 0.05;
  if (ImGui::DragScalar("turning radius (m)", ImGuiDataType_Double, &s.planner.turning_radius,
                        0.01f, &minRadius)) {
    s.planner.turning_radius = std::max(s.planner.turning_radius, minRadius);
    ++state_.version;
    afterChange();
  }
  hint("the Reeds-Shepp radius of the box's supporting edge: how tightly a transfer turns (m)");
  w.track();
  if (ImGui::TreeNode("settings")) {
    // As `pivot plan --NAME` and the scene's planner section have them.
    settingFields(regraspSettingsTable(), settings);
    ImGui::TreePop();
  }

  // Plan and Cancel each keep their place, the one that does not apply greyed out: a double
  // click on Plan must not cancel the run it started.
  const bool running = state_.job.running();
  ImGui::BeginDisabled(running);
  if (button("Plan")) startPlanning();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!running);
  if (button("Cancel")) state_.job.cancel();
  ImGui::EndDisabled();
  if (running) {
    const PlannerProgress p = state_.job.progress();
    ImGui::Text("%s  %.2f s", phaseName(p.phase), p.elapsed_s);
    ImGui::Text("walk %d  object %d (critical %d)", p.walk_nodes, p.object_nodes, p.critical_nodes);
    ImGui::Text("grasp nodes %d  regrasp links %d", p.grasp_nodes, p.regrasp_links);
  }
  if (!state_.planMessage.empty()) ImGui::TextWrapped("%s", state_.planMessage.c_str());
  ImGui::BeginDisabled(!state_.plan);
  if (button("Export plan...")) choose(GuiState::Choice::ExportPlan);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(state_.events.empty());
  if (button("Export trace...")) choose(GuiState::Choice::ExportTrace);
  ImGui::EndDisabled();
  if (state_.plan && state_.plannedVersion != state_.version)
    ImGui::TextColored({0.85f, 0.5f, 0.1f, 1}, "the scene changed since: this plan is stale");
}

void GuiApp::debuggerPanel() {
  if (!state_.cursor) {
    ImGui::TextWrapped("Plan first (Plan tab): the debugger steps through the planner's trace.");
    return;
  }
  const RoadmapState& rs = state_.cursor->state();
  ImGui::Text("event %zu of %zu, phase %s", state_.cursor->count(), state_.events.size(),
              phaseName(rs.phase));
  // Three lines kept for the event's words, however many it takes: the controls below stay put.
  ImGui::BeginChild("event", {0, 3 * ImGui::GetTextLineHeightWithSpacing()});
  if (const TraceEvent* e = state_.cursor->current())
    ImGui::TextWrapped("%s", describeEvent(*e).c_str());
  ImGui::EndChild();
  ImGui::Separator();
  ImGui::Text("object roadmap: %d nodes, %d edges, %d components", rs.object.nodeCount(),
              rs.object.edgeCount(), componentCount(rs.object));
  for (std::size_t g = 0; g < rs.grasps.size(); ++g)
    ImGui::TextColored(colour(render::palette::graspColour(static_cast<int>(g))),
                       "grasp %zu: %d nodes, %d edges", g, rs.grasps[g].nodeCount(),
                       rs.grasps[g].edgeCount());
  ImGui::Text("regrasp roadmap: %d nodes, %d links", rs.regrasp.nodeCount(),
              rs.regrasp.edgeCount());

  ImGui::Separator();
  auto layer = [&](const char* label, render::Layer l) { layerBox(state_.layers, label, l); };
  layer("object roadmap", render::Layer::Object);
  ImGui::SameLine();
  layer("grasps", render::Layer::Grasps);
  ImGui::SameLine();
  layer("regrasp", render::Layer::Regrasp);
  layer("diffusion", render::Layer::Diffusion);
  ImGui::SameLine();
  layer("walking", render::Layer::Walk);
  ImGui::SameLine();
  layer("plan", render::Layer::Plan);
  ImGui::SameLine();
  layer("legend", render::Layer::Legend);
  for (std::size_t g = 0; g < rs.grasps.size() && g < 63; ++g) {
    bool on = state_.layers.showsGrasp(static_cast<int>(g));
    const std::string label = "grasp " + std::to_string(g);
    if (g % 4 != 0) ImGui::SameLine();
    if (ImGui::Checkbox(label.c_str(), &on)) {
      if (on)
        state_.layers.grasps |= std::uint64_t{1} << g;
      else
        state_.layers.grasps &= ~(std::uint64_t{1} << g);
    }
  }

  ImGui::Separator();
  for (const auto& n : {state_.hovered, state_.picked}) {
    if (!n) continue;
    const Roadmap& r = rs.roadmap(n->roadmap);
    if (n->node >= r.nodeCount()) continue;
    const RoadmapNode& node = r.node(n->node);
    ImGui::Text("%s: node %d of the %s roadmap", n == state_.picked ? "picked" : "hovered", n->node,
                n->roadmap.name().c_str());
    ImGui::Text("  at %s, %s, component %d, %zu edges", poseText(node.q).c_str(),
                nodeKindName(node.kind), r.component(n->node), r.incident(n->node).size());
  }
}

void GuiApp::playbackPanel() {
  if (!state_.plan) {
    ImGui::TextWrapped("Plan first (Plan tab): playback shows the plan's box and robot.");
    return;
  }
  const PlanPlayback clock(*state_.plan);
  const Motion* motion = currentMotion();
  if (!motion) {
    if (state_.motionJob.valid()) {
      ImGui::Text("making the whole-body motion... %d %%", state_.motionPercent->load());
      ImGui::SameLine();
      if (button("Cancel motion")) *state_.motionStop = true;
    } else if (robot_) {
      if (button("Make whole-body motion")) startMotion();
      if (ImGui::TreeNode("motion settings")) {
        // As `pivot motion --NAME` and the scene's motion section have them.
        settingFields(motionSettingsTable(), state_.motionSettings);
        ImGui::TreePop();
      }
    } else {
      ImGui::TextDisabled("no robot model: %s", state_.scene.robot.model.c_str());
    }
  }
  if (!state_.motionMessage.empty()) ImGui::TextWrapped("%s", state_.motionMessage.c_str());
  if (motion) {
    const MotionFrame& f = frameAt(*motion, state_.time);
    ImGui::Text("%s, support %s, %s", motionPhaseName(f.phase), supportName(f.support),
                f.grasp ? "holding the box" : "hands free");
    ImGui::Text("CoM (%.2f, %.2f, %.2f)  ZMP (%.2f, %.2f)", f.com.x(), f.com.y(), f.com.z(),
                f.zmp.x(), f.zmp.y());
    if (button("Export motion...")) choose(GuiState::Choice::ExportMotion);
    state_.balance = balanceWindow(*motion, state_.time, 3.0, 240);
    drawBalanceChart(state_.balance);
    bool contacts = state_.layers.has(render::Layer::Contacts);
    if (ImGui::Checkbox("links touching in red", &contacts))
      state_.layers.set(render::Layer::Contacts, contacts);
    // The motion executed with contacts (docs/simulation.md), drawn see-through over it.
    if (state_.simulationJob.valid()) {
      ImGui::Text("simulating in MuJoCo... %d %%", state_.simulationPercent->load());
      ImGui::SameLine();
      if (button("Cancel simulation")) *state_.simulationStop = true;
    } else if (robot_ && button("Simulate in MuJoCo")) {
      startSimulation();
    }
    if (ImGui::TreeNode("physics settings")) {
      // As `pivot simulate --NAME` and the scene's physics section have them.
      settingFields(physicsSettingsTable(), state_.physics);
      ImGui::Checkbox("closed loop", &state_.physics.closed_loop);
      hint(
          "the plan moves with the soles as they stand, and each step lands its foot back "
          "towards its planned place; off, the joints track the motion as it is");
      ImGui::Checkbox("balance stabilizer", &state_.physics.stabilize);
      hint("foot damping with DCM feedback, on top of the closed loop");
      ImGui::TreePop();
    }
    if (state_.simulation) ImGui::Checkbox("show the simulation", &state_.showSimulation);
    if (!state_.simulationMessage.empty())
      ImGui::TextWrapped("%s", state_.simulationMessage.c_str());
  }
  const PlanState ps = clock.at(state_.time);
  if (!motion && ps.segment >= 0) {
    const PlanSegment& seg = state_.plan->segments[static_cast<std::size_t>(ps.segment)];
    if (seg.type == PlanSegment::Type::Transfer)
      ImGui::Text("segment %d: carrying the box with grasp %d", ps.segment, seg.grasp);
    else
      ImGui::Text("segment %d: walking from grasp %d to grasp %d", ps.segment, seg.from_grasp,
                  seg.to_grasp);
    ImGui::Text("box %s", poseText(ps.object).c_str());
    ImGui::Text("robot %s", poseText(ps.robot).c_str());
  }
  // The same switches as the debugger's: one set of layers for every view.
  layerBox(state_.layers, "plan", render::Layer::Plan);
  hint("trails, footprints and regrasp points (also in Debug)");
  ImGui::SameLine();
  layerBox(state_.layers, "robot", render::Layer::Robot);
  ImGui::SameLine();
  layerBox(state_.layers, "legend", render::Layer::Legend);
  ImGui::SameLine();
  layerBox(state_.layers, "footprints", render::Layer::Footprints);
  hint("the obstacles' outlines as planning sees them (F)");
  ImGui::Separator();
  ImGui::Text("Regrasps");
  int k = 0;
  for (std::size_t i = 0; i < state_.plan->segments.size(); ++i) {
    const PlanSegment& seg = state_.plan->segments[i];
    if (seg.type != PlanSegment::Type::Transit || seg.samples.empty()) continue;
    ++k;
    const std::string label =
        "regrasp " + std::to_string(k) + ": grasp " + std::to_string(seg.from_grasp) + " to " +
        std::to_string(seg.to_grasp) + " at " + poseText(seg.samples.front().object);
    if (button(label.c_str())) {
      state_.time = clock.segmentStart(static_cast<int>(i));
      if (motion) {
        // The k-th release of the motion is the k-th regrasp.
        int releases = 0;
        for (const MotionEvent& e : motion->events)
          if (e.type == MotionEventType::Release && ++releases == k) {
            state_.time = e.t;
            break;
          }
      }
      state_.playing = false;
    }
  }
  if (k == 0) ImGui::TextDisabled("none: the robot never lets go");
}

namespace {

// A plan statistic's value in words: the unit from the key's suffix (_s, _m), integers whole
// with thousands apart, lists joined.
std::string statText(const Json& v, const std::string& key) {
  char buf[64];
  if (v.is_number_integer() || v.is_number_unsigned()) {
    std::string digits = std::to_string(v.get<std::int64_t>());
    for (int at = static_cast<int>(digits.size()) - 3; at > (digits[0] == '-' ? 1 : 0); at -= 3)
      digits.insert(static_cast<std::size_t>(at), ",");
    return digits;
  }
  if (v.is_number()) {
    const double x = v.get<double>();
    std::snprintf(buf, sizeof buf,
                  key.ends_with("_s")   ? "%.3f s"
                  : key.ends_with("_m") ? "%.2f m"
                                        : "%.4g",
                  x);
    return buf;
  }
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_array()) {
    std::string out;
    for (const Json& item : v) out += (out.empty() ? "" : ", ") + statText(item, key);
    return out.empty() ? "none" : out;
  }
  if (v.is_object()) {
    std::string out;
    for (auto it = v.begin(); it != v.end(); ++it)
      out += (out.empty() ? "" : ", ") + statText(it.value(), key) + " " + it.key();
    return out;
  }
  return v.dump();
}

// "optimized_length_m" -> "optimized length": the unit goes with the value.
std::string statLabel(std::string key) {
  for (const char* unit : {"_s", "_m"})
    if (key.size() > 2 && key.ends_with(unit)) key.resize(key.size() - 2);
  std::replace(key.begin(), key.end(), '_', ' ');
  return key;
}

}  // namespace

void GuiApp::statsPanel() {
  if (!state_.plan) {
    ImGui::TextWrapped("No plan yet.");
    return;
  }
  const Plan& p = *state_.plan;
  ImGui::Text("%s with seed %llu in %.2f s", statusName(p.status),
              static_cast<unsigned long long>(p.seed), p.planning_time_s);
  const PlanLengths lengths = planLengths(p);
  ImGui::Text("%d regrasps, %zu segments, %zu trace events", p.regrasps(), p.segments.size(),
              state_.events.size());
  ImGui::TextWrapped("path %.2f m: box path %.2f m + walks %.2f m", lengths.total(), lengths.box_m,
                     lengths.walk_m);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "A plan's length, everywhere in Pivot: how far the box's centre travels while it is "
        "carried, plus how far the robot walks alone.");
  if (ImGui::BeginTable("stats", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders)) {
    ImGui::TableSetupColumn("statistic", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
    const auto row = [](const std::string& label, const std::string& value) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(label.c_str());
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", value.c_str());
    };
    for (auto it = p.stats.begin(); it != p.stats.end(); ++it) {
      const Json& v = it.value();
      if (it.key() == "phase_time_s" && v.is_object()) {
        for (auto jt = v.begin(); jt != v.end(); ++jt)
          row("time: " + jt.key(), statText(jt.value(), it.key()));
      } else if (it.key() == "grasp_roadmaps" && v.is_array()) {
        for (std::size_t g = 0; g < v.size(); ++g)
          row("grasp " + std::to_string(g) + " roadmap", statText(v[g], ""));
      } else {
        row(statLabel(it.key()), statText(v, it.key()));
      }
    }
    ImGui::EndTable();
  }
}

void GuiApp::bottomBar() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos({state_.panelWidth, io.DisplaySize.y - kGuiBottomHeight});
  ImGui::SetNextWindowSize({io.DisplaySize.x - state_.panelWidth, kGuiBottomHeight});
  ImGui::Begin("bar", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar);
  if (state_.mode == GuiMode::Playback)
    playbackBar();
  else if (state_.mode == GuiMode::Debug)
    timeline();
  else {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped(
        "Drag objects to move them, the round handle to turn them (or Q/E while dragging), "
        "corners to resize; right drag pans, the wheel zooms; Ctrl+Z undo, Ctrl+S save; F1 "
        "lists every shortcut.");
    ImGui::PopStyleColor();
  }
  if (button("Screenshot")) state_.screenshotRequested = true;
  ImGui::SameLine();
  if (button("Folder...")) choose(GuiState::Choice::ScreenshotFolder);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("where screenshots and videos go: %s", state_.screenshotFolder.c_str());
  ImGui::SameLine();
  if (button(state_.perspective ? "Top view" : "Perspective")) {
    state_.perspective = !state_.perspective;
    // Close to the robot in playback, the whole room otherwise.
    if (state_.perspective && state_.mode == GuiMode::Playback) state_.orbit.distance = 5.0;
  }
  if (state_.frameMs > 0.0) {
    ImGui::SameLine();
    if (animating() && state_.fps > 0.0)
      ImGui::TextDisabled("%.0f fps, frame %.0f ms", state_.fps, state_.frameMs);
    else
      ImGui::TextDisabled("drawn on input, frame %.0f ms", state_.frameMs);
  }
  ImGui::End();
}

namespace {

ImU32 phaseColour(Phase p) {
  switch (p) {
    case Phase::Walk:
      return IM_COL32(196, 226, 190, 255);
    case Phase::Visibility:
      return IM_COL32(188, 212, 238, 255);
    case Phase::Seeding:
      return IM_COL32(238, 228, 176, 255);
    case Phase::Diffusion:
      return IM_COL32(242, 206, 170, 255);
    case Phase::Optimization:
      return IM_COL32(222, 198, 236, 255);
    case Phase::Done:
      break;
  }
  return IM_COL32(215, 215, 215, 255);
}

}  // namespace

void GuiApp::timeline() {
  if (!state_.cursor) {
    ImGui::TextDisabled("no trace yet");
    return;
  }
  TraceTimeline& tl = state_.timeline;
  // A script sets "Step" as it would a slider.
  if (auto it = state_.scriptedValues.find("Step"); it != state_.scriptedValues.end()) {
    seek(static_cast<std::size_t>(std::clamp(it->second, 0.0, double(state_.events.size()))));
    state_.scriptedValues.erase(it);
  }
  tl.follow(state_.cursor->count());

  // The bar: phases as bands, regrasp links as ticks, solutions tall, the present a line.
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float w = std::max(ImGui::GetContentRegionAvail().x, 50.0f), h = 20.0f;
  ImGui::InvisibleButton("timeline", {w, h});
  state_.widgets["timeline"] = {at.x, at.y, at.x + w, at.y + h};
  const auto xOf = [&](std::size_t count) {
    return at.x + w * static_cast<float>(std::clamp(tl.fractionOf(count), 0.0, 1.0));
  };
  const double u = (io.MousePos.x - at.x) / w;
  if (ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) seek(tl.countAt(u));
  if (ImGui::IsItemHovered()) {
    if (io.MouseWheel != 0.0f) tl.zoom(std::pow(0.8, io.MouseWheel), tl.countAt(u));
    const std::size_t c = tl.countAt(u);
    if (c > 0 && c <= state_.events.size())
      ImGui::SetTooltip("event %zu: %s", c, describeEvent(state_.events[c - 1]).c_str());
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(at, {at.x + w, at.y + h}, IM_COL32(235, 235, 235, 255));
  for (std::size_t i = 0; i < tl.marks.size(); ++i) {
    const TraceTimeline::Mark& m = tl.marks[i];
    if (m.type != TraceEvent::Type::Phase) continue;
    std::size_t next = tl.events;
    for (std::size_t j = i + 1; j < tl.marks.size(); ++j)
      if (tl.marks[j].type == TraceEvent::Type::Phase) {
        next = tl.marks[j].event - 1;
        break;
      }
    if (next < tl.from || m.event - 1 > tl.to) continue;
    draw->AddRectFilled({xOf(m.event - 1), at.y}, {xOf(next), at.y + h}, phaseColour(m.phase));
  }
  for (const TraceTimeline::Mark& m : tl.marks) {
    if (m.event < tl.from || m.event > tl.to) continue;
    const float x = xOf(m.event);
    if (m.type == TraceEvent::Type::Regrasp)
      draw->AddLine({x, at.y + h * 0.55f}, {x, at.y + h}, IM_COL32(200, 40, 40, 200));
    else if (m.type == TraceEvent::Type::Solution)
      draw->AddLine({x, at.y}, {x, at.y + h}, IM_COL32(20, 120, 20, 255), 2.0f);
  }
  const float now = xOf(state_.cursor->count());
  draw->AddLine({now, at.y - 2}, {now, at.y + h + 2}, IM_COL32(20, 20, 20, 255), 2.0f);
  draw->AddRect(at, {at.x + w, at.y + h}, IM_COL32(150, 150, 150, 255));

  if (button("|<")) seek(0);
  ImGui::SameLine();
  if (button("<")) seek(state_.cursor->count() > 0 ? state_.cursor->count() - 1 : 0);
  ImGui::SameLine();
  if (button(">")) seek(state_.cursor->count() + 1);
  ImGui::SameLine();
  if (button(">|")) seek(state_.events.size());
  ImGui::SameLine();
  if (button("zoom in")) tl.zoom(0.25, state_.cursor->count());
  ImGui::SameLine();
  if (button("zoom out")) tl.zoom(4.0, state_.cursor->count());
  ImGui::SameLine();
  if (button("whole")) tl.zoom(1e12, 0);
  ImGui::SameLine();
  ImGui::TextDisabled("event %zu of %zu; shown %zu to %zu", state_.cursor->count(),
                      state_.events.size(), tl.from, tl.to);
  const std::pair<const char*, EventFilter> jumps[] = {{"phase", EventFilter::Phase},
                                                       {"critical", EventFilter::Critical},
                                                       {"regrasp", EventFilter::Regrasp},
                                                       {"solution", EventFilter::Solution}};
  bool first = true;
  for (const auto& [name, filter] : jumps) {
    if (!first) ImGui::SameLine();
    first = false;
    const std::string back = std::string("< ") + name, forward = std::string(name) + " >";
    if (button(back.c_str())) state_.cursor->previous(filter);
    ImGui::SameLine();
    if (button(forward.c_str())) state_.cursor->next(filter);
  }
  if (const TraceEvent* e = state_.cursor->current())
    ImGui::TextUnformatted(describeEvent(*e).c_str());
}

void GuiApp::playbackBar() {
  if (!state_.plan) {
    ImGui::TextDisabled("no plan yet");
    return;
  }
  const double duration = playbackDuration();
  ImGui::SetNextItemWidth(-1);
  sliderDouble("Time", state_.time, 0.0, duration, "%.1f s");
  if (button(state_.playing ? "Pause" : "Play")) state_.playing = !state_.playing;
  ImGui::SameLine();
  if (button("Rewind")) state_.time = 0.0;
  ImGui::SameLine();
  ImGui::Checkbox("loop", &state_.loop);
  ImGui::SameLine();
  ImGui::Text("%.1f / %.1f s", state_.time, duration);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(200);
  sliderDouble("speed", state_.speed, 0.25, 16.0, "%.2fx");
  // A video of the whole playback (the motion's if made), seen from above, 10x real time.
  if (!state_.video) {
    if (button("Record video")) startVideo();
  } else {
    if (button("Stop video")) *state_.video->stop = true;
    ImGui::SameLine();
    ImGui::Text("video frame %d of %d", state_.video->done->load(), state_.video->total->load());
  }
  if (!state_.videoMessage.empty()) {
    ImGui::SameLine();
    ImGui::TextUnformatted(state_.videoMessage.c_str());
  }
}

void GuiApp::helpOverlay() {
  if (!state_.showHelp) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos({io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f}, ImGuiCond_Always,
                          {0.5f, 0.5f});
  if (ImGui::Begin("Shortcuts (F1)", &state_.showHelp,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
    if (ImGui::BeginTable("shortcuts", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders)) {
      ImGui::TableSetupColumn("key or mouse");
      ImGui::TableSetupColumn("where");
      ImGui::TableSetupColumn("does");
      ImGui::TableHeadersRow();
      for (const Shortcut& s : guiShortcuts()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.input);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.where);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.what);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

void GuiApp::modals() {
  // Quitting or opening another scene with unsaved edits asks first.
  if ((state_.quitRequested || state_.openRequested) && !ImGui::IsPopupOpen("Unsaved changes")) {
    if (state_.openRequested && !state_.openRequested->empty() && !state_.dirty) {
      open(*state_.openRequested);
      state_.openRequested.reset();
    } else if (state_.quitRequested && !state_.dirty) {
      state_.quit = true;
    } else if (state_.openRequested && state_.openRequested->empty()) {
      if (state_.choosing != GuiState::Choice::Open) choose(GuiState::Choice::Open);
    } else {
      ImGui::OpenPopup("Unsaved changes");
    }
  }
  browse();
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", state_.scene.name.c_str());
    const bool canSave = !state_.path.empty();
    auto proceed = [&] {
      if (state_.quitRequested) state_.quit = true;
      if (state_.openRequested && !state_.openRequested->empty()) open(*state_.openRequested);
      state_.openRequested.reset();
      state_.quitRequested = false;
      ImGui::CloseCurrentPopup();
    };
    if (canSave && button("Save and continue")) {
      if (save()) proceed();
    }
    ImGui::SameLine();
    if (button("Discard")) {
      state_.dirty = false;
      if (state_.openRequested && state_.openRequested->empty()) {
        ImGui::CloseCurrentPopup();  // the file is asked for next
      } else {
        proceed();
      }
    }
    ImGui::SameLine();
    if (button("Cancel##unsaved")) {
      state_.quitRequested = false;
      state_.openRequested.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace pivot::app
