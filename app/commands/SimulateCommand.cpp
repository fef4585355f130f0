#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include <unistd.h>

#include "Command.h"
#include "OptionChecks.h"
#include "SceneLoading.h"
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
  PhysicsSettings physics;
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
  try {
    if (!args.out.empty()) checkWritable(args.out);
    if (!args.motion_out.empty()) checkWritable(args.motion_out);
    if (!args.video.empty()) checkWritable(args.video);
    motion = loadMotion(args.motion);
    auto urdf = findBeside(args.motion, motion.robot);
    if (!urdf) urdf = resolveScenePath(scene, motion.robot);
    if (!urdf) throw InputError(args.motion + ": robot: file '" + motion.robot + "' not found");
    model = RobotModel::load(*urdf);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }

  PhysicsSettings physics = args.physics;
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
  PhysicsSettings& p = args->physics;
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
  // The physics settings (docs/simulation.md), with the defaults they hold.
  struct Knob {
    const char* name;
    double* value;
    double lo, hi;
    const char* help;
  };
  for (const Knob& k : std::initializer_list<Knob>{
           {"--foot-friction", &p.foot_friction, 0, 5, "Coulomb friction of the soles"},
           {"--foot-torsion", &p.foot_torsional_friction, 0, 1,
            "torsional friction of the soles, m (moment per newton pressing)"},
           {"--grip", &p.grasp_max_force_n, 0, 1e4, "the most force each hand's hold gives, N"},
           {"--grip-torque", &p.grasp_max_torque_nm, 0, 1e4,
            "the most torque each hand's hold gives, N m"},
           {"--grasp-stiffness", &p.grasp_stiffness, 0, 1e7, "stiffness of each hand's hold, N/m"},
           {"--grasp-damping", &p.grasp_damping, 0, 1e6, "damping of each hand's hold, N s/m"},
           {"--leg-kp", &p.leg_kp, 0, 1e7, "servo stiffness of the leg joints, N m/rad"},
           {"--leg-kd", &p.leg_kd, 0, 1e5, "servo damping of the leg joints, N m s/rad"},
           {"--kp", &p.kp, 0, 1e7, "servo stiffness of the other joints, N m/rad"},
           {"--kd", &p.kd, 0, 1e5, "servo damping of the other joints, N m s/rad"},
           {"--armature", &p.armature, 0, 100, "reflected rotor inertia of each joint, kg m^2"},
           {"--timestep", &p.timestep_s, 1e-5, 0.01, "physics step, s"},
           {"--foot-damping", &p.balance.foot_damping, 1, 1e6,
            "balance stabilizer: foot damping, N m s/rad (each standing sole turns at its moment "
            "error over this)"},
           {"--foot-return", &p.balance.return_s, 0.01, 100,
            "balance stabilizer: time constant of the soles' turns going back to the plan, s"},
           {"--dcm-gain", &p.balance.dcm_gain, 0, 10,
            "balance stabilizer: the desired ZMP leads the plan's by this times the DCM's error"}})
    sub->add_option(k.name, *k.value, k.help)->check(numberIn(k.lo, k.hi))->capture_default_str();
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
