#include <cstdio>
#include <iostream>
#include <memory>

#include "Command.h"
#include "OptionChecks.h"
#include "SceneLoading.h"
#include "SettingOptions.h"
#include "motion/MotionGenerator.h"
#include "motion/MotionJson.h"
#include "plan/PlanJson.h"
#include "plan/PlanValidator.h"
#include "robot/RobotModel.h"
#include "robot/SceneRobot.h"
#include "scene/AtomicFile.h"
#include "scene/SceneJson.h"

namespace pivot::app {

namespace {

struct MotionArgs {
  std::string scene;
  std::string plan;
  std::string out;
  GivenSettings settings;  ///< of motionSettingsTable()
  bool no_timings = false;
  bool allow_contacts = false;
};

int runMotion(const MotionArgs& args) {
  auto loaded = loadCheckedScene(args.scene, std::cerr, true);
  if (!loaded) return kBadInput;
  const Scene& scene = loaded->scene;
  Plan plan;
  std::optional<RobotModel> model;
  try {
    checkWritable(args.out);
    plan = loadPlan(args.plan);
    model = loadSceneRobot(scene);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }

  warnIfOtherScene(args.plan, plan.scene, scene, std::cerr);
  // The motion generator trusts its plan: what the validator refuses never reaches it.
  if (const PlanReport report = validatePlan(scene, loaded->world, plan); !report.valid()) {
    std::cout << args.plan << ": cannot be executed: not valid: " << report.violation->describe()
              << "\n";
    return kNotSolved;
  }

  MotionSettings settings;
  try {
    settings = sceneMotionSettings(scene);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  applySettingOptions(motionSettingsTable(), args.settings, settings);
  settings.checks.link_contacts_fail = !args.allow_contacts;
  MotionResult result = generateMotion(scene, plan, *model, loaded->world, settings);
  if (!result.ok) {
    std::cout << args.plan << ": cannot be executed: " << result.message << "\n";
    return kNotSolved;
  }
  Motion& motion = result.motion;
  const double seconds = motion.summary.generation_time_s;  // shown even when left out
  if (args.no_timings) motion.summary.generation_time_s = 0.0;
  try {
    saveMotion(motion, args.out);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  const MotionSummary& s = motion.summary;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s: %.1f s of motion, %d pivots, %d steps, hands within %.1f mm, ZMP %.1f cm "
                "inside, generated in %.2f s (%.0fx real time) (%s)",
                scene.name.c_str(), s.duration_s, s.pivots, s.steps, s.max_hand_error_m * 1000.0,
                s.min_zmp_margin_m * 100.0, seconds, seconds > 0.0 ? s.duration_s / seconds : 0.0,
                args.out.c_str());
  std::cout << buf << "\n";
  // Allowed (--allow-contacts), not hidden.
  for (const auto& [what, contacts] :
       {std::pair<const char*, const LinkContacts*>{"obstacles", &result.checks.obstacle_contacts},
        {"the box", &result.checks.box_contacts},
        {"each other", &result.checks.self_contacts}})
    if (contacts->frames > 0)
      std::cerr << "warning: links touch " << what << " in " << contacts->frames
                << " frames, first at " << contacts->first << "\n";
  return kOk;
}

}  // namespace

void addMotionCommand(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<MotionArgs>();
  CLI::App* sub = app.add_subcommand(
      "motion",
      "Turn a plan into HRP-2's whole-body motion (exit 0 written, 1 the plan cannot be "
      "executed, `pivot validate` refusing it included, 2 bad input)");
  sub->add_option("SCENE", args->scene, "pivot-scene/1 file")->required();
  sub->add_option("PLAN", args->plan, "pivot-plan/1 file, solved")->required();
  sub->add_option("--out", args->out, "pivot-motion/1 file to write")->required();
  addSettingOptions(*sub, motionSettingsTable(), args->settings);
  sub->add_flag("--no-timings", args->no_timings,
                "leave the generation time out of the file, so two runs give identical files");
  sub->add_flag("--allow-contacts", args->allow_contacts,
                "write the motion even where a link touches an obstacle, the box beyond the "
                "hands, or another link (counted in its summary and warned about); without it "
                "such a motion is refused (exit 1)");
  sub->callback([&run, args] { run = [args] { return runMotion(*args); }; });
}

}  // namespace pivot::app
