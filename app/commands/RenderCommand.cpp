#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>

#include "Command.h"
#include "OptionChecks.h"
#include "SceneLoading.h"
#include "VideoRecording.h"
#include "motion/MotionJson.h"
#include "plan/PlanJson.h"
#include "plan/PlanPlayback.h"
#include "plan/PlanValidator.h"
#include "render/OffscreenView.h"
#include "render/Png.h"
#include "robot/SceneRobot.h"
#include "scene/AtomicFile.h"
#include "scene/SceneJson.h"
#include "trace/TraceJson.h"
#include "trace/TraceReplay.h"

namespace pivot::app {

namespace {

struct RenderArgs {
  std::string scene;
  std::string plan;
  std::string trace;
  std::string motion;
  std::string simulation;
  std::optional<long long> step;
  std::string phase;
  std::optional<double> time;
  std::string camera = "top";
  std::string size = "1280x720";
  std::string layers = "default";
  std::string out;
  std::string video;
  int fps = 30;
  double speed = 10.0;
  double growth_s = 20.0;
};

// Bigger pictures are a typo, not a wish; the renderer's own limit is checked later.
constexpr int kMaxSide = 16384;

std::optional<render::Size> parseSize(const std::string& text) {
  static const std::regex pattern("([0-9]{1,6})x([0-9]{1,6})");
  std::smatch m;
  if (!std::regex_match(text, m, pattern)) return std::nullopt;
  const render::Size s{std::stoi(m[1].str()), std::stoi(m[2].str())};
  if (s.width <= 0 || s.height <= 0 || s.width > kMaxSide || s.height > kMaxSide)
    return std::nullopt;
  return s;
}

// The number of events to replay for --step or --phase, or nothing after printing why.
std::optional<std::size_t> replayCount(const RenderArgs& args, const TraceFile& trace) {
  const std::size_t n = trace.events.size();
  if (args.step) {
    if (*args.step < 0 || static_cast<std::size_t>(*args.step) > n) {
      std::cerr << "pivot render: --step " << *args.step << ": the trace " << args.trace << " has "
                << n << " events, so steps run from 0 to " << n << "\n";
      return std::nullopt;
    }
    return static_cast<std::size_t>(*args.step);
  }
  if (!args.phase.empty()) {
    // The state as the phase ended: every event up to the next phase's start.
    std::optional<std::size_t> begin;
    for (std::size_t i = 0; i < n; ++i) {
      const TraceEvent& e = trace.events[i];
      if (e.type != TraceEvent::Type::Phase) continue;
      if (begin) return i;
      if (args.phase == phaseName(e.phase)) begin = i;
    }
    if (begin) return n;
    std::cerr << "pivot render: --phase " << args.phase << ": the trace " << args.trace
              << " has no such phase; its phases are";
    for (const TraceEvent& e : trace.events)
      if (e.type == TraceEvent::Type::Phase) std::cerr << " " << phaseName(e.phase);
    std::cerr << "\n";
    return std::nullopt;
  }
  return n;
}

int noDisplay(const render::Status& s) {
  std::cerr << "pivot render: cannot render headless: " << s.message
            << "; install the Debian packages libegl1 libegl-mesa0 libgl1-mesa-dri libopengl0\n";
  return kNoDisplay;
}

int writeVideo(const RenderArgs& args, const render::OffscreenView& view, const TraceFile* trace) {
  try {
    const VideoResult r =
        recordVideo(view, trace, {args.fps, args.speed, args.growth_s, {}}, args.video);
    if (r.status.code == render::Status::Code::NoDisplay) return noDisplay(r.status);
    if (!r.status.ok()) {
      std::cerr << "pivot render: " << r.status.message << "\n";
      return kBadInput;
    }
    std::cout << "wrote " << args.video << " (" << view.size.width << "x" << view.size.height
              << ", " << r.frames << " frames at " << args.fps << " fps, "
              << static_cast<double>(r.frames) / args.fps << " s)\n";
    return kOk;
  } catch (const InputError& e) {
    std::cerr << "pivot render: " << e.what() << "\n";
    return kBadInput;
  }
}

int runRender(const RenderArgs& args) {
  const auto size = parseSize(args.size);
  if (!size) {
    std::cerr << "pivot render: --size: expected WxH, two integers from 1 to " << kMaxSide
              << ", got '" << args.size << "'\n";
    return kBadInput;
  }
  render::LayerSet layers = render::LayerSet::defaults();
  if (args.layers != "default") {
    std::string error;
    const auto parsed = render::parseLayers(args.layers, error);
    if (!parsed) {
      std::cerr << "pivot render: --layers: " << error << "\n";
      return kBadInput;
    }
    layers = *parsed;
  }
  if (args.camera != "top" && args.camera != "perspective") {
    std::cerr << "pivot render: --camera: expected top or perspective, got '" << args.camera
              << "'\n";
    return kBadInput;
  }
  if (args.trace.empty() && (args.step || !args.phase.empty())) {
    std::cerr << "pivot render: --step and --phase need --trace\n";
    return kBadInput;
  }
  if (!args.simulation.empty() && args.motion.empty()) {
    std::cerr << "pivot render: --simulation needs --motion (the motion it replays)\n";
    return kBadInput;
  }
  if (args.time && args.plan.empty() && args.motion.empty()) {
    std::cerr << "pivot render: --time needs --plan or --motion\n";
    return kBadInput;
  }
  if (args.out.empty() == args.video.empty()) {
    std::cerr << "pivot render: give --out FILE.png for a picture or --video FILE.mp4 for a "
                 "video\n";
    return kBadInput;
  }
  if (!args.video.empty() && (args.time || args.step || !args.phase.empty())) {
    std::cerr << "pivot render: --video runs through the whole playback or trace: it takes no "
                 "--time, --step or --phase\n";
    return kBadInput;
  }
  if (!args.video.empty() && args.plan.empty() && args.motion.empty() && args.trace.empty()) {
    std::cerr << "pivot render: --video needs --plan or --motion (a playback) or --trace (the "
                 "roadmaps growing)\n";
    return kBadInput;
  }
  auto loaded = loadCheckedScene(args.scene, std::cerr, true);
  if (!loaded) return kBadInput;
  const Scene& scene = loaded->scene;

  std::optional<Plan> plan;
  std::optional<TraceFile> trace;
  std::optional<Motion> motion, simulation;
  try {
    checkWritable(args.video.empty() ? args.out : args.video);
    if (!args.simulation.empty()) simulation = loadMotion(args.simulation);
    if (!args.plan.empty()) plan = loadPlan(args.plan);
    if (!args.trace.empty()) trace = loadTrace(args.trace);
    if (!args.motion.empty()) motion = loadMotion(args.motion);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  if (plan) {
    warnIfOtherScene(args.plan, plan->scene, scene, std::cerr);
    if (const std::optional<std::string> why = planMismatch(scene, *plan)) {
      std::cerr << "pivot render: " << args.plan << ": " << *why << "\n";
      return kBadInput;
    }
  }
  if (trace) warnIfOtherScene(args.trace, trace->header.scene, scene, std::cerr);
  if (motion) {
    if (motion->frames.empty()) {
      std::cerr << "pivot render: " << args.motion << ": the motion has no frames\n";
      return kBadInput;
    }
    const double duration = motion->frames.back().t;
    const double t = args.time.value_or(0.0);
    if (!(t >= 0.0) || t > duration) {
      std::cerr << "pivot render: --time " << t << ": the motion " << args.motion << " lasts "
                << duration << " s, so times run from 0 to " << duration << "\n";
      return kBadInput;
    }
  } else if (args.time) {
    const double duration = PlanPlayback(*plan).duration();
    if (!(*args.time >= 0.0) || *args.time > duration) {
      std::cerr << "pivot render: --time " << *args.time << ": the plan " << args.plan << " lasts "
                << duration << " s at the playback speeds, so times run from 0 to " << duration
                << "\n";
      return kBadInput;
    }
  }
  std::optional<RoadmapState> roadmaps;
  if (trace) {
    if (trace->header.grasps != static_cast<int>(scene.grasps.size())) {
      std::cerr << "pivot render: " << args.trace << ": the trace has " << trace->header.grasps
                << " grasps but the scene " << args.scene << " has " << scene.grasps.size()
                << ": was it planned on another scene?\n";
      return kBadInput;
    }
    const auto count = replayCount(args, *trace);
    if (!count) return kBadInput;
    try {
      roadmaps = replay(trace->events, *count, trace->header.grasps);
    } catch (const std::invalid_argument& e) {
      std::cerr << "pivot render: " << args.trace << ": " << e.what() << "\n";
      return kBadInput;
    }
  }

  // The robot model: the motion's, or the scene's to stand at the plan's --time (its footprint
  // when that cannot be read, a warning as for planning).
  std::optional<RobotModel> model;
  if (motion && layers.has(render::Layer::Robot)) {
    try {
      model =
          loadMotionRobot(*motion, args.motion, "beside the scene",
                          [&](const std::string& name) { return resolveScenePath(scene, name); });
      if (layers.has(render::Layer::Contacts) && !model->profile())
        std::cerr << "pivot render: warning: " << model->source()
                  << ": the robot has no profile: links in contact are not drawn\n";
    } catch (const InputError& e) {
      std::cerr << "pivot render: " << e.what() << "\n";
      return kBadInput;
    }
  } else if (plan && (args.time || !args.video.empty()) && layers.has(render::Layer::Robot)) {
    try {
      model = loadSceneRobot(scene);
    } catch (const InputError& e) {
      std::cerr << "pivot render: warning: " << e.what() << "; drawing the robot's footprint\n";
    }
  }

  render::OffscreenView view;
  view.scene = &scene;
  view.world = &loaded->world;
  view.plan = plan ? &*plan : nullptr;
  view.roadmaps = roadmaps ? &*roadmaps : nullptr;
  if (trace) view.turningRadius = trace->header.turning_radius;
  view.motion = motion ? &*motion : nullptr;
  view.simulated = simulation ? &*simulation : nullptr;
  view.time = args.time;
  view.model = model ? &*model : nullptr;
  view.layers = layers;
  view.perspective = args.camera == "perspective";
  view.size = *size;
  if (!args.video.empty()) return writeVideo(args, view, trace ? &*trace : nullptr);
  render::Image image;
  render::Status s = render::renderOffscreen(view, image);
  if (s.code == render::Status::Code::NoDisplay) return noDisplay(s);
  if (!s.ok()) {
    std::cerr << "pivot render: " << s.message << "\n";
    return kBadInput;
  }
  if (s = render::writePng(image, args.out); !s.ok()) {
    std::cerr << "pivot render: " << s.message << "\n";
    return kBadInput;
  }
  std::cout << "wrote " << args.out << " (" << size->width << "x" << size->height << ")\n";
  return kOk;
}

}  // namespace

void addRenderCommand(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand(
      "render",
      "Draw a scene, and a plan, a trace step, a playback time or a motion frame, to a PNG "
      "without a display "
      "(exit 0 written, 2 bad input, 3 no EGL display)");
  sub->add_option("SCENE", args->scene, "pivot-scene/1 file")->required();
  sub->add_option("--plan", args->plan, "pivot-plan/1 file to draw over the scene");
  sub->add_option("--trace", args->trace, "pivot-trace/1 file whose roadmaps to draw");
  auto* step = sub->add_option("--step", args->step,
                               "draw the roadmaps after the trace's first K events (0 = none; "
                               "default: all of them)");
  auto* phase = sub->add_option("--phase", args->phase,
                                "draw the roadmaps as the phase ended: walk, visibility, "
                                "seeding, diffusion, optimization or done");
  step->excludes(phase);
  sub->add_option("--motion", args->motion,
                  "pivot-motion/1 file: draw HRP-2 and the box as the motion has them at --time");
  sub->add_option("--simulation", args->simulation,
                  "pivot-motion/1 file from pivot simulate --motion-out: the physics replay of "
                  "--motion, drawn see-through over it with its measured ZMP");
  sub->add_option("--time", args->time,
                  "seconds: the frame of --motion, or the playback time of --plan (nominal "
                  "speeds: 0.1 m/s carrying, 0.25 m/s walking)");
  sub->add_option("--camera", args->camera, "top (orthographic, straight down) or perspective")
      ->capture_default_str();
  sub->add_option("--size", args->size, "picture size WxH in pixels")->capture_default_str();
  sub->add_option(
         "--layers", args->layers,
         "comma-separated layers: grid, obstacles, boxes, object, grasps, regrasp, "
         "walk, diffusion, plan, robot, legend, contacts, footprints (the obstacles' outlines "
         "that planning sees), all, none, grasp:<index>; default: all but walk and footprints")
      ->capture_default_str();
  sub->add_option("--out", args->out, "PNG file to write");
  sub->add_option("--video", args->video,
                  "write a video instead (H.264 MP4 through Debian's ffmpeg): the playback of "
                  "--motion or --plan, or with only --trace the roadmaps growing event by event");
  sub->add_option("--fps", args->fps, "video frames per second")
      ->capture_default_str()
      ->check(integerIn(1, 120));
  sub->add_option("--speed", args->speed, "video: playback time per second of video")
      ->capture_default_str()
      ->check(positiveUpTo(1000.0));
  sub->add_option("--growth", args->growth_s, "video of a trace: its length, seconds")
      ->capture_default_str()
      ->check(positiveUpTo(3600.0));
  sub->callback([&run, args] { run = [args] { return runRender(*args); }; });
}

}  // namespace pivot::app
