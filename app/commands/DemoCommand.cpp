#include <algorithm>
#include <iostream>
#include <memory>

#include "Command.h"
#include "SceneLoading.h"
#include "SceneSummary.h"
#include "VideoRecording.h"
#include "motion/MotionGenerator.h"
#include "motion/MotionJson.h"
#include "pipeline/PlanningRun.h"
#include "plan/PlanJson.h"
#include "render/EglContext.h"
#include "render/OrbitCamera.h"
#include "render/Png.h"
#include "render/RobotGeometry.h"
#include "render/SceneRenderer.h"
#include "robot/SceneRobot.h"
#include "scene/AtomicFile.h"
#include "scene/SceneJson.h"
#include "simulate/PhysicsReplay.h"
#include "simulate/SimulationReport.h"
#include "trace/TraceJson.h"

namespace pivot::app {

namespace {

struct DemoArgs {
  std::string scene = "scenes/two_passages.json";
  std::string out = "demo-output";
  bool video = false;
};

// One picture of the contact sheet: the motion's frame at time t, seen from behind the robot.
render::Status renderMotionFrame(render::SceneRenderer& renderer, render::EglContext& context,
                                 const Scene& scene, const Plan& plan, const Motion& motion,
                                 const Motion* simulated, const render::RobotGeometry& body,
                                 double t, const std::string& caption, render::Image& out) {
  const MotionFrame& frame = frameAt(motion, t);
  render::DrawList robot, physics;
  body.build(motion, frame, robot);
  if (simulated) buildSimulatedBody(body, scene, *simulated, frameAt(*simulated, t), physics);
  render::Frame f;
  f.scene = &scene;
  f.plan = &plan;
  f.robot = &robot;
  f.simulated = simulated ? &physics : nullptr;
  f.box = frame.object;
  f.caption = caption;
  f.layers.set(render::Layer::Legend, false);
  render::OrbitCamera camera = render::OrbitCamera::frame(scene.bounds, context.size());
  camera.target = {frame.base.translation().x(), frame.base.translation().y(), 0.6};
  camera.distance = 4.5;
  camera.elevation = 0.55;
  if (render::Status s = renderer.draw(context, camera.view(), f); !s.ok()) return s;
  return context.readPixels(out);
}

int runDemo(const DemoArgs& args) {
  auto loaded = loadCheckedScene(findProjectFile(args.scene), std::cerr);
  if (!loaded) return kBadInput;
  const Scene& scene = loaded->scene;
  printSceneSummary(*loaded, std::cout);
  std::filesystem::create_directories(args.out);
  const std::filesystem::path out(args.out);

  // Plan.
  RegraspSettings settings;
  settings.seed = scene.planner.seed;
  settings.time_limit_s = scene.planner.time_limit_s;
  RegraspPlanner planner(scene, settings);
  const PlanningRun run = runPlanning(planner, scene, settings);
  const Plan& plan = run.plan;
  try {
    savePlan(plan, out / "plan.json");
    saveTrace(planner.trace(),
              {scene.name, settings.seed, static_cast<int>(scene.grasps.size()),
               scene.planner.turning_radius},
              out / "trace.json");
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  if (plan.status != PlanStatus::Solved) {
    std::cout << "not solved: " << plan.message << "\n";
    return kNotSolved;
  }
  std::cout << "planned: " << plan.regrasps() << " regrasps in " << plan.planning_time_s << " s ("
            << (out / "plan.json").string() << ")\n";

  // Whole-body motion.
  std::optional<RobotModel> robot;
  try {
    robot = loadSceneRobot(scene);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  const RobotModel& model = *robot;
  const MotionResult motion = generateMotion(scene, plan, model, loaded->world);
  if (!motion.ok) {
    std::cout << "the plan cannot be executed: " << motion.message << "\n";
    return kNotSolved;
  }
  try {
    saveMotion(motion.motion, out / "motion.json");
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  const MotionSummary& sum = motion.motion.summary;
  std::cout << "motion: " << sum.duration_s << " s, " << sum.pivots << " pivots, " << sum.steps
            << " steps, made in " << sum.generation_time_s << " s ("
            << (out / "motion.json").string() << ")\n";

  // The motion in MuJoCo (docs/simulation.md).
  const PhysicsSettings physics = physicsFor(scene);
  SimulationResult simulation;
  try {
    simulation = simulateMotion(model, scene, motion.motion, physics);
    writeFileAtomically(out / "simulation.json",
                        simulationReportJson(simulation, physics, scene.source.string(),
                                             (out / "motion.json").string())
                                .dump(1) +
                            "\n");
  } catch (const InputError& e) {
    std::cerr << "pivot demo: " << e.what() << "\n";
    return kBadInput;
  }
  std::cout << "physics: " << simulationLine(simulation) << " ("
            << (out / "simulation.json").string() << ")\n";

  // Contact sheet: start, the first two regrasps, goal, and the physics where it ends (the
  // simulated robot and box see-through over the planned ones).
  std::vector<std::pair<double, std::string>> moments = {{0.0, "start"}};
  // A release is a regrasp when the hands grasp the box again after it; the last one, at the
  // goal, is not.
  const std::vector<MotionEvent>& events = motion.motion.events;
  int regrasps = 0;
  for (std::size_t i = 0; i < events.size() && regrasps < 2; ++i) {
    if (events[i].type != MotionEventType::Release) continue;
    const bool graspedAgain =
        std::any_of(events.begin() + static_cast<std::ptrdiff_t>(i) + 1, events.end(),
                    [](const MotionEvent& later) { return later.type == MotionEventType::Grasp; });
    if (graspedAgain) moments.push_back({events[i].t, "regrasp " + std::to_string(++regrasps)});
  }
  moments.push_back({motion.motion.frames.back().t, "goal"});
  const double physicsEnd = simulation.simulated.frames.back().t;
  moments.push_back({physicsEnd, simulation.ok ? "MuJoCo: at the goal" : "MuJoCo: failed"});
  const render::Size tile{640, 400};
  std::unique_ptr<render::EglContext> context;
  if (render::Status s = render::EglContext::create(tile, context); !s.ok()) {
    std::cerr << "pivot demo: no contact sheet: " << s.message << "\n";
    return s.code == render::Status::Code::NoDisplay ? kNoDisplay : kBadInput;
  }
  const int columns = 2, rows = (static_cast<int>(moments.size()) + 1) / 2;
  render::Image sheet{
      tile.width * columns, tile.height * rows,
      std::vector<std::uint8_t>(
          static_cast<std::size_t>(tile.width * columns) * tile.height * rows * 4, 255)};
  {
    std::unique_ptr<render::SceneRenderer> renderer;
    render::Status s = render::SceneRenderer::create(renderer);
    const render::RobotGeometry body(model);
    for (std::size_t i = 0; s.ok() && i < moments.size(); ++i) {
      char caption[96];
      std::snprintf(caption, sizeof caption, "%s, t = %.1f s", moments[i].second.c_str(),
                    moments[i].first);
      render::Image picture;
      const bool last = i + 1 == moments.size();
      s = renderMotionFrame(*renderer, *context, scene, plan, motion.motion,
                            last ? &simulation.simulated : nullptr, body, moments[i].first, caption,
                            picture);
      if (!s.ok()) break;
      const int ox = static_cast<int>(i) % columns * tile.width,
                oy = static_cast<int>(i) / columns * tile.height;
      for (int y = 0; y < tile.height; ++y)
        std::copy_n(picture.rgba.data() + static_cast<std::size_t>(y) * tile.width * 4,
                    tile.width * 4,
                    sheet.rgba.data() + (static_cast<std::size_t>(oy + y) * sheet.width + ox) * 4);
    }
    if (s.ok()) s = render::writePng(sheet, out / "contact_sheet.png");
    if (!s.ok()) {
      std::cerr << "pivot demo: " << s.message << "\n";
      return kBadInput;
    }
  }
  std::cout << "contact sheet: " << (out / "contact_sheet.png").string() << "\n";
  if (!args.video) return kOk;

  // The whole playback, seen from above, 10x real time.
  render::OffscreenView view;
  view.scene = &scene;
  view.world = &loaded->world;
  view.plan = &plan;
  view.motion = &motion.motion;
  view.model = &model;
  view.size = {960, 540};
  try {
    const VideoOptions options;
    const VideoResult r = recordVideo(view, nullptr, options, out / "playback.mp4");
    if (!r.status.ok()) {
      std::cerr << "pivot demo: no video: " << r.status.message << "\n";
      return r.status.code == render::Status::Code::NoDisplay ? kNoDisplay : kBadInput;
    }
    std::cout << "video: " << (out / "playback.mp4").string() << " (" << r.frames << " frames, "
              << options.speed << "x real time)\n";
  } catch (const InputError& e) {
    std::cerr << "pivot demo: " << e.what() << "\n";
    return kBadInput;
  }
  return kOk;
}

}  // namespace

void addDemoCommand(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* sub = app.add_subcommand(
      "demo",
      "The main job without a display: check the two-passage scene, plan it, make HRP-2's "
      "whole-body motion, execute it in MuJoCo and draw a contact sheet (start, regrasps, goal, "
      "where the physics ends) to PNG");
  sub->add_option("SCENE", args->scene, "scene to use")->capture_default_str();
  sub->add_option("--out", args->out,
                  "folder for plan.json, trace.json, motion.json, simulation.json and "
                  "contact_sheet.png")
      ->capture_default_str();
  sub->add_flag("--video", args->video,
                "also write playback.mp4: the whole motion seen from above at 10x real time "
                "(through Debian's ffmpeg)");
  sub->callback([&run, args] { run = [args] { return runDemo(*args); }; });
}

}  // namespace pivot::app
