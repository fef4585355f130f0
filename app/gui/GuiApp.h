#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "BalanceChart.h"
#include "FileBrowser.h"
#include "PlannerJob.h"
#include "SceneHistory.h"
#include "TraceTimeline.h"
#include "collision/CollisionWorld.h"
#include "collision/SceneCheck.h"
#include "motion/MotionGenerator.h"
#include "plan/Plan.h"
#include "plan/PlanPlayback.h"
#include "render/Image.h"
#include "render/OrbitCamera.h"
#include "render/RenderContext.h"
#include "render/RobotGeometry.h"
#include "render/SceneRenderer.h"
#include "render/TopCamera.h"
#include "robot/RobotModel.h"
#include "scene/Scene.h"
#include "simulate/PhysicsReplay.h"
#include "trace/TraceReplay.h"

namespace pivot::app {

/// The layout: a panel on the left (its right edge drags to resize it), a bar at the bottom,
/// the viewport in between.
inline constexpr float kGuiPanelDefaultWidth = 390.0f;
inline constexpr float kGuiPanelMinWidth = 300.0f;
inline constexpr float kGuiBottomHeight = 136.0f;

/// What the left panel shows, and so what the viewport and the bottom bar are for.
enum class GuiMode { Edit, Plan, Debug, Playback, Stats };

/// A scene object the editor can pick: an obstacle, the box at start or at goal.
struct Selection {
  enum class Kind { None, Obstacle, Start, Goal };
  Kind kind = Kind::None;
  int index = -1;  ///< obstacle index
  bool operator==(const Selection&) const = default;
};

/// A screen rectangle of a widget, kept per frame so scripts can press buttons by label.
struct WidgetRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// ImGui::Button that also records its rectangle by label in `widgets`, for scripts.
bool recordedButton(const char* label, std::map<std::string, WidgetRect>& widgets);

/// The whole GUI state in one plain struct (Polyscope's way): panels read and edit it, the
/// viewport draws it; nothing else holds state.
struct GuiState {
  // The document.
  Scene scene;
  std::filesystem::path path;      ///< where Save writes; empty for a new scene
  std::array<char, 512> saveAs{};  ///< the Save As field: the file, after each open and save
  bool dirty = false;
  std::uint64_t version = 1;  ///< bumped by every edit
  SceneHistory history;
  std::uint64_t savedStamp = 0;  ///< the history's stamp when the file was last opened or saved
  std::vector<SceneProblem> problems;
  std::unique_ptr<CollisionWorld> world;
  std::string worldError;  ///< a collision world that cannot be built (a missing mesh)

  // Planning.
  RegraspSettings settings;
  /// What "Simulate in MuJoCo" runs with: the scene's physics section when it was opened, as
  /// the panel's fields then change it (the box's mass and friction stay the scene's).
  PhysicsSettings physics;
  /// What "Make whole-body motion" runs with: the scene's motion section when it was opened,
  /// as the panel's fields then change it.
  MotionSettings motionSettings;
  PlannerJob job;
  std::optional<Plan> plan;
  std::uint64_t planVersion = 0;     ///< bumped when a new plan arrives
  std::uint64_t plannedVersion = 0;  ///< the scene version the plan was made for
  std::vector<TraceEvent> events;
  TraceHeader header;
  std::string planMessage;  ///< the latest run's outcome in words
  /// The running planner's roadmaps as they grow, from the events it streams.
  std::vector<TraceEvent> liveEvents;
  std::unique_ptr<TraceCursor> liveCursor;
  TraceHeader liveHeader;

  // Debugger.
  std::unique_ptr<TraceCursor> cursor;
  render::LayerSet layers = render::LayerSet::defaults();
  struct NodeRef {
    RoadmapRef roadmap;
    int node = -1;
    bool operator==(const NodeRef&) const = default;
  };
  std::optional<NodeRef> hovered, picked;
  TraceTimeline timeline;  ///< the bottom bar's zoomable bar over the trace

  // Whole-body motion of the plan, made on request on a worker thread.
  std::optional<Motion> motion;
  std::uint64_t motionPlanVersion = 0;  ///< the plan it was made from
  std::future<MotionResult> motionJob;
  std::shared_ptr<std::atomic<int>> motionPercent = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<bool>> motionStop = std::make_shared<std::atomic<bool>>(false);
  std::string motionMessage;

  // The motion executed in MuJoCo (pivot simulate), on request on a worker thread; shown
  // see-through over the planned robot while `showSimulation`.
  std::optional<SimulationResult> simulation;
  std::future<SimulationResult> simulationJob;
  std::shared_ptr<std::atomic<int>> simulationPercent = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<bool>> simulationStop = std::make_shared<std::atomic<bool>>(false);
  std::string simulationMessage;
  bool showSimulation = true;
  std::uint64_t motionVersion = 0;     ///< changes with the motion
  std::uint64_t simulatedVersion = 0;  ///< the motion the running simulation replays

  // A video of the playback, recorded on a worker thread into the screenshot folder.
  struct VideoJob {
    std::future<std::string> result;  ///< what happened, in words
    std::shared_ptr<std::atomic<int>> done = std::make_shared<std::atomic<int>>(0);
    std::shared_ptr<std::atomic<int>> total = std::make_shared<std::atomic<int>>(0);
    std::shared_ptr<std::atomic<bool>> stop = std::make_shared<std::atomic<bool>>(false);
  };
  std::optional<VideoJob> video;
  std::string videoMessage;
  int videos = 0;

  // Playback.
  double time = 0.0;
  /// The CoM and ZMP strip chart as last drawn (a script can expect it).
  BalanceWindow balance;
  /// What the viewport drew last frame: the plan, and the walking roadmap (scripts expect them).
  bool planDrawn = false;
  bool walkDrawn = false;
  bool playing = false;
  double speed = 1.0;
  bool loop = false;

  // View and editing.
  GuiMode mode = GuiMode::Edit;
  float panelWidth = kGuiPanelDefaultWidth;  ///< the left panel's, as last drawn
  bool perspective = false;
  render::TopCamera top;
  render::OrbitCamera orbit;
  bool framed = false;
  Selection selection;
  std::string status;  ///< the latest message for the status line

  bool quitRequested = false;
  bool quit = false;
  std::optional<std::filesystem::path> openRequested;  ///< waiting for "discard changes?"
  bool screenshotRequested = false;
  bool showHelp = false;  ///< the F1 list of shortcuts
  /// The window's latest frame: how long it took to build and draw, ms, and the frame rate
  /// while frames follow each other (0 when the window slept before it).
  double frameMs = 0.0;
  double fps = 0.0;
  std::filesystem::path screenshotFolder = ".";
  int screenshots = 0;

  // Choosing a file or folder, and what for.
  enum class Choice { None, Open, SaveAs, ExportPlan, ExportTrace, ExportMotion, ScreenshotFolder };
  Choice choosing = Choice::None;
  FileBrowser browser;
  /// Scenes opened or saved, most recent first (the desktop GUI keeps them between runs).
  std::vector<std::filesystem::path> recent;

  /// Buttons and sliders drawn this frame, by label, for scripts.
  std::map<std::string, WidgetRect> widgets;
  /// Values scripts set on sliders by label, applied when the slider is drawn next.
  std::map<std::string, double> scriptedValues;
};

/// The Pivot GUI: ImGui panels over the shared renderer's viewport. The caller owns the window
/// (or EGL context) and the ImGui context with its back ends, and each frame calls, between
/// ImGui::NewFrame() and ImGui::Render(), buildUi() and then drawViewport().
class GuiApp {
 public:
  /// Loads `scene` (or starts with an empty room when it is empty). Throws InputError for a
  /// scene that cannot be read. A GL context must be current.
  GuiApp(render::RenderContext& context, const std::filesystem::path& scene);
  ~GuiApp();

  /// Builds every panel and handles viewport input for this frame; `dt` is the frame's length.
  void buildUi(double dt);
  /// Draws the scene into the context (before ImGui's draw data goes on top).
  render::Status drawViewport();
  /// Something changes without input: playback running, the planner or the motion generator
  /// at work. Otherwise the window may sleep until the next event.
  bool animating() const;

  GuiState& state() { return state_; }
  const GuiState& state() const { return state_; }

  /// Opens a scene now (no question asked); false and a status message when it cannot be read.
  bool open(const std::filesystem::path& file);
  /// Saves atomically to `file` (the document's path when empty).
  bool save(const std::filesystem::path& file = {});
  /// The world point under a pixel of the window, on the floor.
  Eigen::Vector2d floorAt(double px, double py) const;
  /// The pixel where a floor point appears.
  Eigen::Vector2d pixelOf(double x, double y) const;
  /// Applies a finished edit: records `before` for undo, marks the document and the plan.
  void edited(const Scene& before);
  /// An edit of the scene's planner seed or time limit: recorded and marked, the plan kept.
  void settingEdited(const Scene& before);
  /// Takes back the latest edit (or puts it back); false when there is none.
  bool undo();
  bool redo();

 private:
  void afterChange();
  void takePlannerResult();
  void startPlanning();
  void startMotion();
  void startSimulation();
  void takeSimulationResult();
  /// Forgets the simulation: its motion was replaced (a running one is let finish and ignored).
  void dropSimulation();
  void takeMotionResult();
  void helpOverlay();
  /// Starts choosing a file (or folder) for `choice` in the browser.
  void choose(GuiState::Choice choice);
  /// Draws the browser and acts on what it chose.
  void browse();
  /// Writes the plan, its trace or the motion to `file` (atomically); says so in the status.
  void exportTo(GuiState::Choice what, const std::filesystem::path& file);
  void startVideo();
  void takeVideoResult();
  /// The motion of the current plan, if it has been made.
  const Motion* currentMotion() const;
  double playbackDuration() const;
  void viewportInput();
  void shortcuts();
  void menuBar();
  void leftPanel();
  void bottomBar();
  void modals();
  void scenePanel();
  void obstaclePanel();
  void plannerPanel();
  void debuggerPanel();
  void playbackPanel();
  void statsPanel();
  void timeline();
  void playbackBar();
  bool button(const char* label);
  bool sliderInt(const char* label, int& value, int lo, int hi);
  bool sliderDouble(const char* label, double& value, double lo, double hi, const char* format);
  void seek(std::size_t count);
  std::optional<GuiState::NodeRef> nodeNear(double px, double py) const;
  /// The layers roadmaps are drawn with: the user's, with the walking roadmap while it is
  /// being built.
  render::LayerSet roadmapLayers(const RoadmapState& roadmaps) const;
  render::CameraView cameraView() const;
  render::Insets insets() const;
  void buildOverlay(render::DrawList& out) const;

  render::RenderContext* context_;
  std::unique_ptr<render::SceneRenderer> renderer_;
  std::optional<RobotModel> robot_;
  std::unique_ptr<render::RobotGeometry> robotGeometry_;
  GuiState state_;

  // An edit in progress in the viewport.
  struct Drag {
    enum class Mode { None, Move, Rotate, Resize, Pan, Orbit };
    Mode mode = Mode::None;
    Scene before;
    Eigen::Vector2d grab = Eigen::Vector2d::Zero();  ///< object centre minus grab point
    Eigen::Vector2d lastPixel = Eigen::Vector2d::Zero();
    int corner = 0;
    bool moved = false;
  };
  Drag drag_;
  std::optional<Scene> panelEditBefore_;  ///< the scene when a panel widget was activated
  mutable std::map<std::string, struct MeshExtent> meshExtents_;
};

}  // namespace pivot::app
