#include "GuiApp.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>

#include "EditGeometry.h"
#include "GuiKeys.h"
#include "PlannerOptions.h"
#include "SceneLoading.h"
#include "VideoRecording.h"
#include "collision/Assembly.h"
#include "motion/MotionJson.h"
#include "plan/PlanJson.h"
#include "render/Palette.h"
#include "render/RoadmapGeometry.h"
#include "robot/SceneRobot.h"
#include "scene/SceneJson.h"
#include "simulate/SimulationReport.h"
#include "trace/TraceJson.h"

namespace pivot::app {
namespace {

constexpr double kHandlePx = 22.0;  // yaw handle: this far beyond the object's edge
constexpr double kPickPx = 8.0;     // how close the mouse must be to a node or a handle

Scene emptyRoom() {
  Scene s;
  s.name = "untitled";
  s.bounds = {0, 0, 8, 5};
  s.start = {1.5, 2.5, 0.0};
  s.goal = {6.5, 2.5, 0.0};
  s.grasps = faceGrasps(s.object_sx, s.object_sy, s.robot);
  return s;
}

// The wall clock as HH:MM:SS, to say when a result was made.
std::string clockTime() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char buf[16];
  std::strftime(buf, sizeof buf, "%H:%M:%S", &local);
  return buf;
}

void showInSaveAs(GuiState& state, const std::filesystem::path& file) {
  std::snprintf(state.saveAs.data(), state.saveAs.size(), "%s", file.c_str());
}

// The run settings a scene asks for (its planner, motion and physics sections), read before
// anything changes: a bad one throws.
struct SceneRunSettings {
  RegraspSettings planner;
  MotionSettings motion;
  PhysicsSettings physics;
};
SceneRunSettings sceneRunSettings(const Scene& scene) {
  return {sceneRegraspSettings(scene), sceneMotionSettings(scene), physicsFor(scene)};
}

// Takes them, with the method and additions the user chose kept.
void adoptSceneSettings(GuiState& state, SceneRunSettings run) {
  run.planner.method = state.settings.method;
  run.planner.without = state.settings.without;
  run.planner.optimize = state.settings.optimize;
  state.settings = run.planner;
  state.physics = run.physics;
  state.motionSettings = run.motion;
}

}  // namespace

GuiApp::GuiApp(render::RenderContext& context, const std::filesystem::path& scene)
    : context_(&context) {
  if (render::Status s = render::SceneRenderer::create(renderer_); !s.ok())
    throw InputError("cannot start the renderer: " + s.message);
  if (scene.empty()) {
    state_.scene = emptyRoom();
  } else {
    state_.scene = loadScene(scene);
    adoptSceneSettings(state_, sceneRunSettings(state_.scene));
    state_.path = scene;
    showInSaveAs(state_, scene);
    rememberFile(state_.recent, scene);
  }
  afterChange();
  state_.dirty = false;
  state_.savedStamp = state_.history.stamp();
}

GuiApp::~GuiApp() {
  state_.job.cancel();
  state_.job.join();
  if (state_.motionJob.valid()) {
    *state_.motionStop = true;  // closing the window does not wait for the whole motion
    state_.motionJob.wait();
  }
  if (state_.simulationJob.valid()) {
    *state_.simulationStop = true;
    state_.simulationJob.wait();
  }
  if (state_.video) {
    *state_.video->stop = true;
    state_.video->result.wait();
  }
  renderer_.reset();
}

bool GuiApp::animating() const {
  return state_.playing || state_.job.pending() || state_.motionJob.valid() ||
         state_.simulationJob.valid() || state_.video.has_value();
}

bool GuiApp::open(const std::filesystem::path& file) {
  try {
    Scene scene = loadScene(file);
    const SceneRunSettings run = sceneRunSettings(scene);
    state_.job.cancel();
    state_.job.join();
    state_.job.take();
    state_.scene = std::move(scene);
    adoptSceneSettings(state_, run);
    state_.path = file;
    showInSaveAs(state_, file);
    state_.history.clear();
    // Nothing of the last scene's results stays: plan, trace, motion and what was said of them.
    state_.plan.reset();
    ++state_.planVersion;
    state_.planMessage.clear();
    state_.motion.reset();
    state_.motionMessage.clear();
    dropSimulation();
    state_.events.clear();
    state_.cursor.reset();
    state_.selection = {};
    state_.framed = false;
    ++state_.version;
    afterChange();
    state_.dirty = false;
    state_.savedStamp = state_.history.stamp();
    state_.status = "opened " + file.string();
    rememberFile(state_.recent, file);
    return true;
  } catch (const InputError& e) {
    state_.status = e.what();
    return false;
  }
}

bool GuiApp::save(const std::filesystem::path& file) {
  const std::filesystem::path target = file.empty() ? state_.path : file;
  if (target.empty()) {
    state_.status = "save: the scene has no file yet; use Save As";
    return false;
  }
  try {
    // Saved elsewhere, the scene's relative file names must still find their files.
    Scene moved = state_.scene;
    moveScene(moved, target);
    saveScene(moved, target);
    state_.scene.robot.model = moved.robot.model;
    for (std::size_t i = 0; i < moved.obstacles.size(); ++i)
      if (const auto* m = std::get_if<MeshObstacle>(&moved.obstacles[i].shape))
        std::get<MeshObstacle>(state_.scene.obstacles[i].shape).file = m->file;
    state_.scene.source = moved.source;
    state_.path = target;
    showInSaveAs(state_, target);
    state_.dirty = false;
    state_.savedStamp = state_.history.stamp();
    state_.status = "saved " + target.string();
    rememberFile(state_.recent, target);
    return true;
  } catch (const InputError& e) {
    state_.status = e.what();
    return false;
  }
}

void GuiApp::edited(const Scene& before) {
  state_.history.record(before);
  ++state_.version;
  state_.dirty = true;
  afterChange();
}

void GuiApp::settingEdited(const Scene& before) {
  // The scene's planner seed or time limit: saved with the scene and undone like any edit,
  // but the plan made before still fits the scene.
  state_.history.record(before);
  state_.dirty = true;
}

bool GuiApp::undo() {
  if (!state_.history.undo(state_.scene)) return false;
  ++state_.version;
  state_.dirty = state_.history.stamp() != state_.savedStamp;
  afterChange();
  return true;
}

bool GuiApp::redo() {
  if (!state_.history.redo(state_.scene)) return false;
  ++state_.version;
  state_.dirty = state_.history.stamp() != state_.savedStamp;
  afterChange();
  return true;
}

void GuiApp::afterChange() {
  Scene& s = state_.scene;
  // Face grasps follow the box's size and the robot's footprint.
  if (s.grasps_are_faces) s.grasps = faceGrasps(s.object_sx, s.object_sy, s.robot);
  state_.problems.clear();
  state_.worldError.clear();
  try {
    state_.world = std::make_unique<CollisionWorld>(s);
    state_.problems = checkScene(s, *state_.world);
  } catch (const std::exception& e) {
    state_.world.reset();
    state_.worldError = e.what();
  }
  // The robot model, for playback; its footprint stands in when it cannot be read.
  if (!robot_) {
    try {
      robot_ = loadSceneRobot(s);
      robotGeometry_ = std::make_unique<render::RobotGeometry>(*robot_);
    } catch (const InputError&) {
      robot_.reset();
      robotGeometry_.reset();
    }
  }
}

void GuiApp::startPlanning() {
  // A scene `pivot check` refuses is not planned: the planner would fail on it for a reason
  // further down (no free grasp, unreachable) and hide the one that matters.
  const auto error = std::find_if(state_.problems.begin(), state_.problems.end(),
                                  [](const SceneProblem& p) { return p.error; });
  if (!state_.worldError.empty() || error != state_.problems.end()) {
    const auto errors = std::count_if(state_.problems.begin(), state_.problems.end(),
                                      [](const SceneProblem& p) { return p.error; });
    state_.planMessage =
        "cannot plan: " +
        (state_.worldError.empty() ? error->path + ": " + error->message : state_.worldError);
    if (errors > 1)
      state_.planMessage +=
          " (and " + std::to_string(errors - 1) + " more problems, listed in the Scene tab)";
    return;
  }
  // Seed and time limit come from the scene's planner section, which the Plan tab edits.
  state_.settings.seed = state_.scene.planner.seed;
  state_.settings.time_limit_s = state_.scene.planner.time_limit_s;
  const RegraspSettings& settings = state_.settings;
  state_.plannedVersion = state_.version;
  state_.liveEvents.clear();
  state_.liveHeader = {state_.scene.name, settings.seed,
                       static_cast<int>(state_.scene.grasps.size()),
                       state_.scene.planner.turning_radius};
  state_.liveCursor = std::make_unique<TraceCursor>(state_.liveEvents,
                                                    static_cast<int>(state_.scene.grasps.size()));
  state_.job.start(state_.scene, settings);
  state_.planMessage = "planning...";
}

void GuiApp::takePlannerResult() {
  if (state_.liveCursor) {
    std::vector<TraceEvent> more = state_.job.takeLiveEvents();
    state_.liveEvents.insert(state_.liveEvents.end(), more.begin(), more.end());
    try {
      state_.liveCursor->seek(state_.liveEvents.size());
    } catch (const std::invalid_argument&) {
      state_.liveCursor.reset();  // a trace that does not replay: shown when it is done
    }
  }
  std::optional<PlannerResult> r = state_.job.take();
  if (!r) return;
  if (!r->error.empty()) {
    state_.planMessage = "cannot plan: " + r->error;
    return;
  }
  // The motion was made from the plan this run replaces.
  state_.motion.reset();
  state_.motionMessage.clear();
  dropSimulation();
  // A run let go after Cancel hands over no trace: what it streamed is kept instead.
  const bool streamed = r->letGo && state_.liveCursor && !state_.liveEvents.empty();
  state_.events = streamed ? state_.liveEvents : std::move(r->events);
  state_.header = streamed ? state_.liveHeader : r->header;
  state_.cursor = std::make_unique<TraceCursor>(state_.events, state_.header.grasps);
  state_.timeline.reset(state_.events);
  state_.cursor->seek(state_.events.size());
  state_.picked.reset();
  state_.hovered.reset();
  state_.time = 0.0;
  state_.playing = false;
  if (r->cancelled) {
    state_.plan.reset();
    state_.planMessage =
        !r->letGo ? "cancelled after " + std::to_string(state_.events.size()) + " trace events"
        : streamed
            ? "cancelled; the planner had not stopped within " +
                  std::to_string(PlannerJob::kCancelWait.count()) + " ms: the " +
                  std::to_string(state_.events.size()) +
                  " trace events it had streamed are kept, the rest dropped"
            : "cancelled; the planner had not stopped within " +
                  std::to_string(PlannerJob::kCancelWait.count()) + " ms, so its trace was dropped";
  } else if (r->plan.status == PlanStatus::Solved) {
    state_.plan = std::move(r->plan);
    char buf[128];
    const int regrasps = state_.plan->regrasps();
    std::snprintf(buf, sizeof buf, "solved with %d regrasp%s in %.2f s, about %.0f s of motion",
                  regrasps, regrasps == 1 ? "" : "s", state_.plan->planning_time_s,
                  state_.plan->stats.value("motion_time_s", 0.0));
    state_.planMessage = buf;
  } else {
    state_.planMessage = std::string(statusName(r->plan.status)) + ": " + r->plan.message;
    state_.plan.reset();
  }
  state_.planMessage += " (" + clockTime() + ")";
  ++state_.planVersion;
}

void GuiApp::startMotion() {
  if (!state_.plan || !robot_ || state_.motionJob.valid()) return;
  state_.motionMessage.clear();  // the panel shows the progress meanwhile
  state_.motionPlanVersion = state_.planVersion;
  *state_.motionPercent = 0;
  *state_.motionStop = false;
  // The worker gets copies and its own collision world: the editor may change the scene.
  state_.motionJob =
      std::async(std::launch::async, [scene = state_.scene, plan = *state_.plan, model = *robot_,
                                      motionSettings = state_.motionSettings,
                                      percent = state_.motionPercent, stop = state_.motionStop]() {
        try {
          const CollisionWorld world(scene);
          // Shown with its touching links in red, not refused.
          MotionSettings settings = motionSettings;
          settings.checks.link_contacts_fail = false;
          const auto progress = [&](double done) {
            *percent = static_cast<int>(100.0 * done);
            return !*stop;
          };
          return generateMotion(scene, plan, model, world, settings, progress);
        } catch (const std::exception& e) {
          MotionResult r;
          r.message = e.what();
          return r;
        }
      });
}

void GuiApp::startSimulation() {
  const Motion* motion = currentMotion();
  if (!motion || !robot_ || state_.simulationJob.valid()) return;
  state_.simulationMessage.clear();  // the panel shows the progress meanwhile
  state_.simulatedVersion = state_.motionVersion;
  *state_.simulationPercent = 0;
  *state_.simulationStop = false;
  PhysicsSettings physics = state_.physics;
  physics.box_mass_kg = state_.scene.object_mass;
  physics.box_friction = state_.scene.object_friction;
  // The worker gets copies: the editor may change the scene.
  state_.simulationJob = std::async(
      std::launch::async, [scene = state_.scene, motion = *motion, model = *robot_, physics,
                           percent = state_.simulationPercent, stop = state_.simulationStop]() {
        try {
          return simulateMotion(model, scene, motion, physics, [&](double fraction) {
            *percent = static_cast<int>(fraction * 100.0);
            return !*stop;
          });
        } catch (const std::exception& e) {
          SimulationResult r;
          r.failure = std::string("cannot simulate: ") + e.what();
          return r;
        }
      });
}

void GuiApp::takeSimulationResult() {
  if (!state_.simulationJob.valid() ||
      state_.simulationJob.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return;
  SimulationResult r = state_.simulationJob.get();
  if (state_.simulatedVersion != state_.motionVersion) return;  // for a motion since replaced
  if (r.stopped) {
    state_.simulationMessage = "simulation stopped (" + clockTime() + ")";
    return;
  }
  if (r.samples.empty()) {
    state_.simulationMessage = r.failure;
    return;
  }
  state_.simulationMessage = "MuJoCo: " + simulationLine(r) + " (" + clockTime() + ")";
  state_.simulation = std::move(r);
}

void GuiApp::dropSimulation() {
  state_.simulation.reset();
  state_.simulationMessage.clear();
  ++state_.motionVersion;
}

void GuiApp::startVideo() {
  if (!state_.plan || state_.video) return;
  GuiState::VideoJob job;
  std::error_code ec;
  std::filesystem::create_directories(state_.screenshotFolder, ec);
  const std::filesystem::path file =
      state_.screenshotFolder / ("pivot-video-" + std::to_string(++state_.videos) + ".mp4");
  std::optional<Motion> motion;
  if (const Motion* m = currentMotion()) motion = *m;
  // The worker gets copies and its own collision world and EGL context.
  job.result = std::async(std::launch::async,
                          [scene = state_.scene, plan = *state_.plan, motion = std::move(motion),
                           model = robot_, layers = state_.layers, file, done = job.done,
                           total = job.total, stop = job.stop]() -> std::string {
                            try {
                              const CollisionWorld world(scene);
                              render::OffscreenView view;
                              view.scene = &scene;
                              view.world = &world;
                              view.plan = &plan;
                              view.motion = motion ? &*motion : nullptr;
                              view.model = model ? &*model : nullptr;
                              view.layers = layers;
                              view.size = {1280, 720};
                              VideoOptions options;
                              options.progress = [&](int d, int t) {
                                *done = d;
                                *total = t;
                                return !*stop;
                              };
                              const VideoResult r = recordVideo(view, nullptr, options, file);
                              if (!r.status.ok()) return "no video: " + r.status.message;
                              return "wrote " + file.string() + " (" + std::to_string(r.frames) +
                                     " frames, " + std::to_string(static_cast<int>(options.speed)) +
                                     "x real time)";
                            } catch (const std::exception& e) {
                              return std::string("no video: ") + e.what();
                            }
                          });
  state_.video = std::move(job);
  state_.videoMessage.clear();
}

void GuiApp::takeVideoResult() {
  if (!state_.video ||
      state_.video->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return;
  state_.videoMessage = state_.video->result.get() + " (" + clockTime() + ")";
  state_.video.reset();
}

void GuiApp::takeMotionResult() {
  if (!state_.motionJob.valid() ||
      state_.motionJob.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return;
  MotionResult r = state_.motionJob.get();
  if (state_.motionPlanVersion != state_.planVersion) return;  // made for a plan since replaced
  dropSimulation();
  if (r.stopped) {
    state_.motion.reset();
    state_.motionMessage = "motion cancelled (" + clockTime() + ")";
    return;
  }
  if (!r.ok) {
    state_.motion.reset();
    state_.motionMessage = "cannot make the motion: " + r.message;
    return;
  }
  state_.motion = std::move(r.motion);
  char buf[160];
  std::snprintf(buf, sizeof buf, "motion: %.1f s, %d pivots, %d steps, made in %.1f s",
                state_.motion->summary.duration_s, state_.motion->summary.pivots,
                state_.motion->summary.steps, state_.motion->summary.generation_time_s);
  state_.motionMessage = buf + (" (" + clockTime() + ")");
  if (const std::string contacts = describeLinkContacts(state_.motion->summary); !contacts.empty())
    state_.motionMessage += "\n" + contacts;
  state_.time = 0.0;
}

const Motion* GuiApp::currentMotion() const {
  if (!state_.motion || !state_.plan || state_.motionPlanVersion != state_.planVersion ||
      state_.motion->frames.empty())
    return nullptr;
  return &*state_.motion;
}

double GuiApp::playbackDuration() const {
  if (const Motion* m = currentMotion()) return m->frames.back().t;
  return state_.plan ? PlanPlayback(*state_.plan).duration() : 0.0;
}

render::Insets GuiApp::insets() const {
  const float menu = ImGui::GetFrameHeight();
  return {static_cast<int>(state_.panelWidth), 0, static_cast<int>(menu),
          static_cast<int>(kGuiBottomHeight)};
}

render::CameraView GuiApp::cameraView() const {
  return state_.perspective ? state_.orbit.view() : state_.top.view();
}

Eigen::Vector2d GuiApp::floorAt(double px, double py) const {
  if (!state_.perspective) return {state_.top.worldX(px), state_.top.worldY(py)};
  Eigen::Vector3d origin, direction;
  state_.orbit.ray(px, py, origin, direction);
  if (std::abs(direction.z()) < 1e-9) return {origin.x(), origin.y()};
  const double t = -origin.z() / direction.z();
  const Eigen::Vector3d p = origin + t * direction;
  return {p.x(), p.y()};
}

Eigen::Vector2d GuiApp::pixelOf(double x, double y) const {
  if (!state_.perspective) return {state_.top.pixelX(x), state_.top.pixelY(y)};
  const Eigen::Vector4f c =
      state_.orbit.view().worldToClip *
      Eigen::Vector4f(static_cast<float>(x), static_cast<float>(y), 0.0f, 1.0f);
  const render::Size v = state_.orbit.viewport;
  return {(c.x() / c.w() + 1.0) / 2.0 * v.width, (1.0 - c.y() / c.w()) / 2.0 * v.height};
}

render::LayerSet GuiApp::roadmapLayers(const RoadmapState& roadmaps) const {
  render::LayerSet layers = state_.layers;
  // The walking roadmap is all there is to see while it is being built.
  if (roadmaps.phase == Phase::Walk) layers.set(render::Layer::Walk, true);
  return layers;
}

std::optional<GuiState::NodeRef> GuiApp::nodeNear(double px, double py) const {
  if (!state_.cursor) return std::nullopt;
  const RoadmapState& rs = state_.cursor->state();
  std::optional<GuiState::NodeRef> best;
  double bestD = kPickPx;
  std::vector<RoadmapRef> refs = {
      {RoadmapRef::Kind::Object, 0}, {RoadmapRef::Kind::Regrasp, 0}, {RoadmapRef::Kind::Walk, 0}};
  for (int g = 0; g < static_cast<int>(rs.grasps.size()); ++g)
    refs.push_back({RoadmapRef::Kind::Grasp, g});
  for (const RoadmapRef& ref : refs) {
    if (!roadmapLayers(rs).showsRoadmap(ref)) continue;
    const render::RoadmapGeometry where(state_.scene, ref, state_.header.turning_radius);
    const Roadmap& r = rs.roadmap(ref);
    for (int i = 0; i < r.nodeCount(); ++i) {
      const Pose2 p = where.nodePoint(r.node(i).q);
      const Eigen::Vector2d s = pixelOf(p.x, p.y);
      const double d = std::hypot(s.x() - px, s.y() - py);
      if (d < bestD) {
        bestD = d;
        best = GuiState::NodeRef{ref, i};
      }
    }
  }
  return best;
}

void GuiApp::seek(std::size_t count) {
  if (!state_.cursor) return;
  state_.cursor->seek(count);
  state_.picked.reset();
}

void GuiApp::viewportInput() {
  ImGuiIO& io = ImGui::GetIO();
  const double mx = io.MousePos.x, my = io.MousePos.y;
  const bool overUi = io.WantCaptureMouse;
  const double mpp = cameraView().metersPerPixel;
  const Eigen::Vector2d world = floorAt(mx, my);

  // Zoom about the mouse, pan with the right (or middle) button; orbit in perspective.
  if (!overUi && io.MouseWheel != 0.0f) {
    const double factor = std::pow(0.85, io.MouseWheel);
    if (state_.perspective) {
      state_.orbit.distance = std::clamp(state_.orbit.distance * factor, 0.5, 500.0);
    } else {
      state_.top.metersPerPixel = std::clamp(state_.top.metersPerPixel * factor, 1e-4, 10.0);
      const Eigen::Vector2d after = floorAt(mx, my);
      state_.top.centerX += world.x() - after.x();
      state_.top.centerY += world.y() - after.y();
    }
  }
  const bool panButton =
      ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle);
  if (drag_.mode == Drag::Mode::None && !overUi &&
      (ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
       ImGui::IsMouseClicked(ImGuiMouseButton_Middle))) {
    drag_.mode = state_.perspective ? Drag::Mode::Orbit : Drag::Mode::Pan;
    drag_.lastPixel = {mx, my};
  }
  if (drag_.mode == Drag::Mode::Pan || drag_.mode == Drag::Mode::Orbit) {
    const Eigen::Vector2d d = Eigen::Vector2d(mx, my) - drag_.lastPixel;
    drag_.lastPixel = {mx, my};
    if (drag_.mode == Drag::Mode::Pan) {
      state_.top.centerX -= d.x() * state_.top.metersPerPixel;
      state_.top.centerY += d.y() * state_.top.metersPerPixel;
    } else {
      state_.orbit.azimuth -= d.x() * 0.008;
      state_.orbit.elevation = std::clamp(state_.orbit.elevation + d.y() * 0.008, 0.05, 1.55);
    }
    if (!panButton) drag_.mode = Drag::Mode::None;
    return;
  }

  state_.hovered.reset();
  if (!overUi && (state_.mode == GuiMode::Debug)) state_.hovered = nodeNear(mx, my);
  if (state_.hovered && state_.cursor) {
    const Roadmap& r = state_.cursor->state().roadmap(state_.hovered->roadmap);
    const RoadmapNode& n = r.node(state_.hovered->node);
    ImGui::SetTooltip("%s roadmap, node %d: %s\n(%.2f, %.2f, %.1f deg)\ncomponent %d",
                      state_.hovered->roadmap.name().c_str(), state_.hovered->node,
                      nodeKindName(n.kind), n.q.x, n.q.y, n.q.yaw * 180.0 / std::numbers::pi,
                      r.component(state_.hovered->node));
  }

  // Left button: pick a node (debugger) or pick and drag a scene object (editor).
  if (!overUi && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && drag_.mode == Drag::Mode::None) {
    if (state_.mode == GuiMode::Debug) {
      state_.picked = state_.hovered;
    } else if (state_.mode == GuiMode::Edit) {
      const EditHandle h =
          handleAt(state_.scene, state_.selection, world, mpp, kHandlePx, kPickPx, meshExtents_);
      if (h.kind != EditHandle::Kind::None) {
        drag_.mode = h.kind == EditHandle::Kind::Yaw ? Drag::Mode::Rotate : Drag::Mode::Resize;
        drag_.corner = h.corner;
      } else {
        state_.selection = pickAt(state_.scene, world, meshExtents_);
        if (state_.selection.kind != Selection::Kind::None) {
          drag_.mode = Drag::Mode::Move;
          const Pose2 p = selectionPose(state_.scene, state_.selection);
          drag_.grab = Eigen::Vector2d(p.x, p.y) - world;
        }
      }
      drag_.before = state_.scene;
      drag_.moved = false;
    }
  }
  if (drag_.mode == Drag::Mode::Move || drag_.mode == Drag::Mode::Rotate ||
      drag_.mode == Drag::Mode::Resize) {
    Pose2 p = selectionPose(state_.scene, state_.selection);
    if (drag_.mode == Drag::Mode::Move) {
      p.x = world.x() + drag_.grab.x();
      p.y = world.y() + drag_.grab.y();
      setSelectionPose(state_.scene, state_.selection, p);
    } else if (drag_.mode == Drag::Mode::Rotate) {
      p.yaw = std::atan2(world.y() - p.y, world.x() - p.x);
      setSelectionPose(state_.scene, state_.selection, p);
    } else {
      resizeSelection(state_.scene, state_.selection, drag_.corner, world);
    }
    // Q and E turn what is being dragged by 5 degrees.
    const double step = 5.0 * std::numbers::pi / 180.0;
    if (ImGui::IsKeyPressed(keys::kQ) || ImGui::IsKeyPressed(keys::kE)) {
      Pose2 q = selectionPose(state_.scene, state_.selection);
      q.yaw = wrapAngle(q.yaw + (ImGui::IsKeyPressed(keys::kQ) ? step : -step));
      setSelectionPose(state_.scene, state_.selection, q);
    }
    drag_.moved = true;
    ++state_.version;  // redraw as it moves; the history entry comes when the drag ends
    afterChange();
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      drag_.mode = Drag::Mode::None;
      if (drag_.moved && !(drag_.before.obstacles.size() == state_.scene.obstacles.size() &&
                           selectionPose(drag_.before, state_.selection) ==
                               selectionPose(state_.scene, state_.selection) &&
                           sameSize(drag_.before, state_.scene, state_.selection)))
        edited(drag_.before);
    }
  } else if (drag_.mode != Drag::Mode::None && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    drag_.mode = Drag::Mode::None;
  }
}

render::Status GuiApp::drawViewport() {
  const render::Size size = context_->size();
  // A new scene, a resized window or panel: the scene is framed again in the space left.
  if (!state_.framed || state_.top.viewport.width != size.width ||
      state_.top.viewport.height != size.height) {
    state_.top = render::TopCamera::frame(state_.scene.bounds, size, 0.05, insets());
    state_.orbit = render::OrbitCamera::frame(state_.scene.bounds, size);
    state_.framed = true;
  }
  render::Frame f;
  f.scene = &state_.scene;
  f.sceneVersion = state_.version;
  const bool debugging = state_.mode == GuiMode::Debug && state_.cursor;
  // The debugger shows the plan only from the event that found it on, not over the roadmaps
  // as they stood before.
  const bool showPlan = state_.plan.has_value() && (!debugging || state_.cursor->state().solved);
  f.plan = showPlan ? &*state_.plan : nullptr;
  f.planVersion = state_.planVersion;
  f.layers = state_.layers;
  if (state_.world) f.footprints = &state_.world->footprints();
  f.legendTop = insets().top;
  if (state_.job.running() && state_.liveCursor && state_.mode != GuiMode::Playback) {
    // Planning: the roadmaps as far as the planner has streamed them.
    f.roadmaps = &state_.liveCursor->state();
    f.turningRadius = state_.scene.planner.turning_radius;
    f.layers = roadmapLayers(state_.liveCursor->state());
    f.plan = nullptr;
  } else if (debugging) {
    f.roadmaps = &state_.cursor->state();
    f.turningRadius = state_.header.turning_radius;
    f.layers = roadmapLayers(state_.cursor->state());
  }
  state_.planDrawn = f.plan != nullptr && f.layers.has(render::Layer::Plan);
  state_.walkDrawn = f.roadmaps != nullptr && f.layers.has(render::Layer::Walk);
  render::DrawList robotBody, simulatedBody;
  if (const Motion* m = currentMotion(); m && state_.mode == GuiMode::Playback) {
    // The whole-body motion's frame: HRP-2 as the IK made it, the box tilted.
    const MotionFrame& frame = frameAt(*m, state_.time);
    f.box = frame.object;
    // In perspective the camera follows the robot.
    state_.orbit.target = {frame.base.translation().x(), frame.base.translation().y(), 0.6};
    if (robot_ && robotGeometry_ && state_.layers.has(render::Layer::Robot)) {
      std::vector<bool> contacts;
      if (state_.layers.has(render::Layer::Contacts) && state_.world)
        contacts = linksInContact(state_.scene, *state_.world, *robot_, *m, frame);
      robotGeometry_->build(*m, frame, robotBody, &contacts);
      f.robot = &robotBody;
      f.robotContacts = std::find(contacts.begin(), contacts.end(), true) != contacts.end();
      if (state_.simulation && state_.showSimulation) {
        const Motion& sim = state_.simulation->simulated;
        render::buildSimulatedBody(*robotGeometry_, state_.scene, sim, frameAt(sim, state_.time),
                                   simulatedBody);
        f.simulated = &simulatedBody;
      }
    }
  } else if (state_.mode == GuiMode::Playback && showPlan) {
    f.time = state_.time;
    const PlanState at = PlanPlayback(*state_.plan).at(state_.time);
    state_.orbit.target = {at.robot.x, at.robot.y, 0.6};
    if (robot_ && robotGeometry_ && state_.layers.has(render::Layer::Robot)) {
      const Eigen::VectorXd q = standingConfiguration(*robot_);
      robotGeometry_->build(standingBase(*robot_, q, at.robot), q, robotBody);
      f.robot = &robotBody;
    }
  }
  render::DrawList overlay;
  buildOverlay(overlay);
  f.highlight = &overlay;
  return renderer_->draw(*context_, cameraView(), f);
}

void GuiApp::buildOverlay(render::DrawList& out) const {
  const double mpp = cameraView().metersPerPixel;
  auto outline = [&](const Pose2& p, double sx, double sy, render::Rgba c) {
    const Pose2 corners[4] = {compose(p, {-sx / 2, -sy / 2, 0}), compose(p, {sx / 2, -sy / 2, 0}),
                              compose(p, {sx / 2, sy / 2, 0}), compose(p, {-sx / 2, sy / 2, 0})};
    for (int i = 0; i < 4; ++i) {
      const Pose2 &a = corners[i], &b = corners[(i + 1) % 4];
      out.line({a.x, a.y, 0.03}, {b.x, b.y, 0.03}, c);
    }
  };
  // Start and goal in red while they collide (the panel says with what).
  const render::Rgba red{0.9f, 0.1f, 0.1f, 1.0f};
  for (const SceneProblem& p : state_.problems) {
    if (!p.error) continue;
    if (p.path == "start")
      outline(state_.scene.start, state_.scene.object_sx + 0.04, state_.scene.object_sy + 0.04,
              red);
    if (p.path == "goal")
      outline(state_.scene.goal, state_.scene.object_sx + 0.04, state_.scene.object_sy + 0.04, red);
  }
  const bool boxPicked = state_.selection.kind == Selection::Kind::Start ||
                         state_.selection.kind == Selection::Kind::Goal;
  if (state_.mode == GuiMode::Edit && boxPicked && state_.world) {
    // The robot at every grasp of the picked box: green where it is free, red where it hits.
    const Pose2 object = selectionPose(state_.scene, state_.selection);
    const Rect f = holdingFootprint(state_.scene.robot);
    for (int g = 0; g < static_cast<int>(state_.scene.grasps.size()); ++g) {
      const bool free =
          state_.world->obstaclesHit(holdingRobotAssembly(state_.scene, g), object).empty();
      outline(compose(robotPoseForGrasp(state_.scene, object, g), f.center), f.sx, f.sy,
              free ? render::Rgba{0.15f, 0.65f, 0.25f, 1.0f} : red);
    }
  }
  if (state_.mode == GuiMode::Edit && state_.selection.kind != Selection::Kind::None) {
    const Pose2 p = selectionPose(state_.scene, state_.selection);
    const Eigen::Vector2d size = selectionSize(state_.scene, state_.selection, meshExtents_);
    const render::Rgba sel{0.10f, 0.55f, 0.95f, 1.0f};
    outline(p, size.x() + 4 * mpp, size.y() + 4 * mpp, sel);
    for (const EditHandle& h :
         handlesOf(state_.scene, state_.selection, mpp, kHandlePx, meshExtents_)) {
      if (h.kind == EditHandle::Kind::Yaw) {
        out.line({p.x, p.y, 0.03}, {h.at.x(), h.at.y(), 0.03}, sel);
        out.marker(h.at.x(), h.at.y(), 0.05, render::MarkerShape::Disc, 11, sel);
      } else {
        out.marker(h.at.x(), h.at.y(), 0.05, render::MarkerShape::Square, 9, sel);
      }
    }
  }
  if (state_.mode == GuiMode::Debug && state_.cursor) {
    const RoadmapState& rs = state_.cursor->state();
    // The latest event: its node ringed, its edge or regrasp link drawn over the rest.
    if (const TraceEvent* e = state_.cursor->current()) {
      const render::Rgba mark{0.05f, 0.05f, 0.05f, 1.0f};
      if (e->type == TraceEvent::Type::Node) {
        const render::RoadmapGeometry g(state_.scene, e->roadmap, state_.header.turning_radius);
        const Pose2 p = g.nodePoint(e->q);
        out.marker(p.x, p.y, 0.06, render::MarkerShape::Ring, 20, mark);
      } else if (e->type == TraceEvent::Type::Edge || e->type == TraceEvent::Type::Regrasp) {
        const render::RoadmapGeometry g(state_.scene, e->roadmap, state_.header.turning_radius);
        const Roadmap& r = rs.roadmap(e->roadmap);
        if (e->id >= 0 && e->id < r.edgeCount()) {
          const auto points =
              render::sampleCurve(g.edgeCurve(r, e->id,
                                              e->roadmap.kind == RoadmapRef::Kind::Regrasp
                                                  ? std::span<const PlanarPath>(rs.regraspWalks)
                                                  : std::span<const PlanarPath>()));
          for (std::size_t i = 1; i < points.size(); ++i)
            out.line({points[i - 1].x, points[i - 1].y, 0.04}, {points[i].x, points[i].y, 0.04},
                     mark);
        }
      }
    }
    for (const auto& n : {state_.hovered, state_.picked}) {
      if (!n) continue;
      const render::RoadmapGeometry g(state_.scene, n->roadmap, state_.header.turning_radius);
      const Roadmap& r = rs.roadmap(n->roadmap);
      if (n->node >= r.nodeCount()) continue;
      const Pose2 p = g.nodePoint(r.node(n->node).q);
      if (n == state_.picked) {
        const render::Rgba hi{1.0f, 0.45f, 0.0f, 1.0f};
        const bool walks = n->roadmap.kind == RoadmapRef::Kind::Regrasp;
        for (int e : r.incident(n->node)) {
          const auto points =
              render::sampleCurve(g.edgeCurve(r, e,
                                              walks ? std::span<const PlanarPath>(rs.regraspWalks)
                                                    : std::span<const PlanarPath>()));
          for (std::size_t i = 1; i < points.size(); ++i)
            out.line({points[i - 1].x, points[i - 1].y, 0.04}, {points[i].x, points[i].y, 0.04},
                     hi);
        }
        out.marker(p.x, p.y, 0.06, render::MarkerShape::Ring, 16, hi);
      } else {
        out.marker(p.x, p.y, 0.06, render::MarkerShape::Ring, 14, {0.1f, 0.1f, 0.1f, 1.0f});
      }
    }
  }
}

void GuiApp::choose(GuiState::Choice choice) {
  using Choice = GuiState::Choice;
  std::error_code ec;
  const std::filesystem::path here = state_.path.empty()
                                         ? std::filesystem::current_path(ec)
                                         : std::filesystem::absolute(state_.path, ec).parent_path();
  const std::string stem = state_.path.empty() ? state_.scene.name : state_.path.stem().string();
  FileBrowser::Request r;
  r.folder = here;
  r.extension = ".json";
  r.asksToReplace = choice != Choice::Open && choice != Choice::ScreenshotFolder;
  switch (choice) {
    case Choice::Open:
      r.title = "Open scene";
      r.confirm = "Open";
      break;
    case Choice::SaveAs:
      r.title = "Save scene as";
      r.confirm = "Save";
      r.name = state_.path.empty() ? stem + ".json" : state_.path.filename().string();
      break;
    case Choice::ExportPlan:
      r.title = "Export the plan";
      r.confirm = "Export";
      r.name = stem + "_plan.json";
      break;
    case Choice::ExportTrace:
      r.title = "Export the trace";
      r.confirm = "Export";
      r.name = stem + "_trace.json";
      break;
    case Choice::ExportMotion:
      r.title = "Export the motion";
      r.confirm = "Export";
      r.name = stem + "_motion.json";
      break;
    case Choice::ScreenshotFolder:
      r.title = "Screenshot folder";
      r.confirm = "Choose";
      r.folder = std::filesystem::absolute(state_.screenshotFolder, ec);
      r.folders = true;
      break;
    case Choice::None:
      return;
  }
  state_.choosing = choice;
  state_.browser.start(std::move(r));
}

void GuiApp::browse() {
  using Choice = GuiState::Choice;
  if (state_.choosing == Choice::None) return;
  const std::optional<std::filesystem::path> file =
      state_.browser.draw(state_.recent, state_.widgets);
  if (state_.browser.choosing()) return;
  const Choice what = state_.choosing;
  state_.choosing = Choice::None;
  if (!file) {
    if (what == Choice::Open) state_.openRequested.reset();  // given up: nothing is opened
    return;
  }
  switch (what) {
    case Choice::Open:
      state_.openRequested = *file;  // opened by modals(): the edits were saved or let go
      break;
    case Choice::SaveAs:
      save(*file);
      break;
    case Choice::ScreenshotFolder:
      state_.screenshotFolder = *file;
      state_.status = "screenshots and videos go to " + file->string();
      break;
    default:
      exportTo(what, *file);
  }
}

void GuiApp::exportTo(GuiState::Choice what, const std::filesystem::path& file) {
  using Choice = GuiState::Choice;
  try {
    if (what == Choice::ExportPlan && state_.plan) {
      savePlan(*state_.plan, file);
      state_.status = "exported the plan to " + file.string();
    } else if (what == Choice::ExportTrace && !state_.events.empty()) {
      saveTrace(state_.events, state_.header, file);
      state_.status = "exported the trace (" + std::to_string(state_.events.size()) +
                      " events) to " + file.string();
    } else if (const Motion* m = currentMotion(); what == Choice::ExportMotion && m) {
      saveMotion(*m, file);
      state_.status = "exported the motion to " + file.string();
    } else {
      state_.status = "nothing to export: plan first (and make the motion for a motion)";
    }
  } catch (const InputError& e) {
    state_.status = std::string("export: ") + e.what();
  }
}

}  // namespace pivot::app
