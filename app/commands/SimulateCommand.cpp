#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include <unistd.h>

#include "Command.h"
#include "OptionChecks.h"
#include "SceneLoading.h"
#include "SettingOptions.h"
#include "VideoRecording.h"
#include "motion/MotionJson.h"
#include "robot/RobotModel.h"
#include "scene/AtomicFile.h"
#include "scene/SceneJson.h"
#include "simulate/PhysicsReplay.h"
#include "simulate/SimulationReport.h"

namespace pivot::app {

namespace {

struct SimulateArgs {
  std::string scene;
  std::string motion;
  std::string out;
  std::string motion_out;
  std::string video;
  int fps = 30;
  double speed = 10.0;
  GivenSettings physics;  ///< of physicsSettingsTable()
  // The scene's unless given.
  std::optional<double> box_mass;
  std::optional<double> box_friction;
  bool quiet = false;
  bool open_loop = false;
  bool no_stabilizer = false;
};

// The planned motion's playback with the simulated robot and box see-through over it.
int writeVideo(const SimulateArgs& args, const Scene& scene, const CollisionWorld& world,
               const Motion& planned, const Motion& simulated, const RobotModel& model) {
  render::OffscreenView view;
  view.scene = &scene;
  view.world = &world;
  view.motion = &planned;
  view.simulated = &simulated;
  view.model = &model;
  view.perspective = true;
  try {
    const VideoResult r = recordVideo(view, nullptr, {args.fps, args.speed, 20.0, {}}, args.video);
    if (!r.status.ok()) {
      std::cerr << "pivot simulate: --video: " << r.status.message << "\n";
      return r.status.code == render::Status::Code::NoDisplay ? kNoDisplay : kBadInput;
    }
    if (!args.quiet)
      std::cerr << "wrote " << args.video << " (" << r.frames << " frames at " << args.fps
                << " fps)\n";
    return kOk;
  } catch (const InputError& e) {
    std::cerr << "pivot simulate: --video: " << e.what() << "\n";
    return kBadInput;
  }
}

int runSimulate(const SimulateArgs& args) {
  // MuJoCo's messages on stderr, not in its own log file in the working folder.
  setMujocoMessageHandlers(
      [](const char* text) { std::cerr << "MuJoCo warning: " << text << "\n"; },
      [](const char* text) {
        std::cerr << "pivot simulate: MuJoCo failed: " << text << "\n";
        std::exit(kBadInput);
      });
  auto loaded = loadCheckedScene(args.scene, std::cerr, true);
  if (!loaded) return kBadInput;
  const Scene& scene = loaded->scene;
  Motion motion;
  std::optional<RobotModel> model;
  PhysicsSettings physics;
  try {
    if (!args.out.empty()) checkWritable(args.out);
    if (!args.motion_out.empty()) checkWritable(args.motion_out);
    if (!args.video.empty()) checkWritable(args.video);
    motion = loadMotion(args.motion);
    physics = physicsFor(scene);  // with the scene's physics section, checked
    model = loadMotionRobot(motion, args.motion, "beside the motion and beside the scene",
                            [&](const std::string& name) {
                              auto path = findBeside(args.motion, name);
                              return path ? path : resolveScenePath(scene, name);
                            });
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }

  applySettingOptions(physicsSettingsTable(), args.physics, physics);
  physics.box_mass_kg = args.box_mass.value_or(scene.object_mass);
  physics.box_friction = args.box_friction.value_or(scene.object_friction);
  physics.closed_loop = !args.open_loop;
  physics.stabilize = !args.no_stabilizer;
  SimulationResult result;
  try {
    const bool tty = !args.quiet && isatty(fileno(stderr));
    result = simulateMotion(*model, scene, motion, physics, [&](double fraction) {
      if (tty) std::fprintf(stderr, "\rsimulating: %3.0f %%", fraction * 100.0);
      return true;
    });
    if (tty) std::fprintf(stderr, "\r                    \r");
  } catch (const InputError& e) {
    std::cerr << args.motion << ": " << e.what() << "\n";
    return kBadInput;
  }
  for (const std::string& what : result.left_out) std::cerr << "warning: " << what << "\n";

  try {
    if (!args.out.empty())
      writeFileAtomically(
          args.out, simulationReportJson(result, physics, args.scene, args.motion).dump(1) + "\n");
    if (!args.motion_out.empty()) saveMotion(result.simulated, args.motion_out);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  std::cout << scene.name << ": " << simulationLine(result) << "\n";
  if (!args.video.empty())
    if (const int code = writeVideo(args, scene, loaded->world, motion, result.simulated, *model))
      return code;
  return result.ok ? kOk : kNotSolved;
}

}  // namespace

void addSimulateCommand(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand(
      "simulate",
      "Execute a whole-body motion in MuJoCo with contacts: the joints track it, the hands hold "
      "the box through the grasp model, nothing else moves robot or box (exit 0 upright with "
      "the box at its goal, 1 a fall, a lost box or a box off its goal, 2 bad input)");
  sub->add_option("SCENE", args->scene, "pivot-scene/1 file the motion was made for")->required();
  sub->add_option("MOTION", args->motion, "pivot-motion/1 file")->required();
  sub->add_option("--out", args->out, "pivot-simulation/1 report to write (JSON)");
  sub->add_option("--motion-out", args->motion_out,
                  "the robot and the box as simulated, as a pivot-motion/1 file (to render or "
                  "play back)");
  sub->add_option("--video", args->video,
                  "also write a video (H.264 MP4 through ffmpeg): the motion's playback with the "
                  "simulated robot and box see-through over it");
  sub->add_option("--fps", args->fps, "video frames per second")
      ->check(CLI::Range(1, 120))
      ->capture_default_str();
  sub->add_option("--speed", args->speed, "video: simulated seconds per second of video")
      ->check(positiveUpTo(1000))
      ->capture_default_str();
  sub->add_option("--box-mass", args->box_mass,
                  "the box's mass, kg (default: the scene's object.mass, 10 unless set)")
      ->check(positiveUpTo(1000));
  sub->add_option("--box-friction", args->box_friction,
                  "Coulomb friction of the box on the floor (default: the scene's "
                  "object.friction, 0.6 unless set)")
      ->check(positiveUpTo(5));
  // The physics settings (docs/simulation.md, "Settings"), each an option.
  addSettingOptions(*sub, physicsSettingsTable(), args->physics);
  sub->add_flag("--open-loop", args->open_loop,
                "no feedback: the joints track the motion as it is, and the robot drifts with its "
                "feet (by default the plan moves with the soles as they stand and each step "
                "lands its foot back towards its planned place)");
  sub->add_flag("--no-stabilizer", args->no_stabilizer,
                "closed loop without the balance stabilizer (foot damping with DCM feedback): the "
                "stiff robot rocks on its soles' edges");
  sub->add_flag("--quiet", args->quiet, "no progress on stderr");
  sub->callback([&run, args] { run = [args] { return runSimulate(*args); }; });
}

}  // namespace pivot::app
