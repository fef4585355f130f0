#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "Command.h"
#include "PlannerOptions.h"
#include "SceneLoading.h"
#include "pipeline/PlanningRun.h"
#include "plan/PlanJson.h"
#include "plan/PlanValidator.h"
#include "scene/AtomicFile.h"
#include "trace/TraceJson.h"

namespace pivot::app {

namespace {

struct PlanArgs {
  std::string scene;
  std::string out;
  std::string trace;
  bool quiet = false;
  bool no_timings = false;
  PlannerOptions planner;
};

void printProgress(const PlannerProgress& p) {
  std::fprintf(
      stderr,
      "\r  %-12s walk %4d  object %4d (critical %3d)  grasp nodes %5d  regrasp links %4d  %6.2f s ",
      phaseName(p.phase), p.walk_nodes, p.object_nodes, p.critical_nodes, p.grasp_nodes,
      p.regrasp_links, p.elapsed_s);
  std::fflush(stderr);
}

// Clock readings are the only part of a plan that differs between two runs of one seed.
void dropTimings(Plan& plan) {
  plan.planning_time_s = 0.0;
  plan.stats.erase("phase_time_s");
}

// The default plan file: the scene's name made into a file name in the working folder, so a
// name like "../x" or "/etc/y" cannot choose where the plan goes.
std::string defaultPlanFile(const std::string& sceneName) {
  std::string name;
  for (const char c : sceneName) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '-' || (c == '.' && !name.empty());
    name += plain ? c : '_';
  }
  if (name.size() > 100) name.resize(100);
  return (name.empty() ? std::string("scene") : name) + ".plan.json";
}

int runPlan(const PlanArgs& args) {
  // The time limit counts from here: reading the scene and building its world count too.
  const auto started = std::chrono::steady_clock::now();
  auto loaded = loadCheckedScene(args.scene, std::cerr, args.quiet);
  if (!loaded) return kBadInput;
  const Scene& scene = loaded->scene;
  RegraspSettings settings = args.planner.settingsFor(scene);
  settings.clock_start = started;
  const std::string out = args.out.empty() ? defaultPlanFile(scene.name) : args.out;
  try {
    checkWritable(out);
    if (!args.trace.empty()) checkWritable(args.trace);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }

  const bool showProgress = !args.quiet && ::isatty(STDERR_FILENO);
  RegraspPlanner planner(scene, settings);
  PlanningRun run = runPlanning(planner, scene, settings, nullptr,
                                showProgress ? RegraspPlanner::ProgressCallback(printProgress)
                                             : RegraspPlanner::ProgressCallback());
  if (showProgress) std::fprintf(stderr, "\n");
  const double seconds = run.plan.planning_time_s;  // shown even when left out of the file
  if (args.no_timings) dropTimings(run.plan);
  try {
    savePlan(run.plan, out);
    if (!args.trace.empty())
      saveTrace(planner.trace(),
                {scene.name, settings.seed, static_cast<int>(scene.grasps.size()),
                 scene.planner.turning_radius},
                args.trace);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  const Plan& plan = run.plan;
  if (plan.status != PlanStatus::Solved) {
    std::cout << scene.name << ": " << statusName(plan.status) << ": " << plan.message << " ("
              << out << ")\n";
    return kNotSolved;
  }
  const PlanReport report = validatePlan(scene, planner.world(), plan);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%s: solved with %d regrasps in %.2f s: box path %.2f m, walk %.2f m, about %.0f s "
                "of motion (%s)",
                scene.name.c_str(), plan.regrasps(), seconds, report.object_path_m, report.walk_m,
                plan.stats.value("motion_time_s", 0.0), out.c_str());
  std::cout << buf << "\n";
  return kOk;
}

}  // namespace

void addPlanCommand(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub = app.add_subcommand(
      "plan",
      "Plan the box's pivoting path with regrasps (exit 0 solved, 1 not solved, 2 bad input)");
  sub->add_option("SCENE", args->scene, "pivot-scene/1 file")->required();
  sub->add_option("--out", args->out,
                  "plan file to write (default: <scene name>.plan.json in the working folder, "
                  "characters other than letters, digits, '_', '-' and '.' made '_')");
  sub->add_option("--trace", args->trace, "also write the planner's trace (pivot-trace/1) here");
  args->planner.addTo(*sub, true);
  sub->add_flag("--quiet", args->quiet, "no progress and no warnings on standard error");
  sub->add_flag(
      "--no-timings", args->no_timings,
      "leave clock readings out of the plan, so two runs of one seed give identical files");
  sub->callback([&run, args] { run = [args] { return runPlan(*args); }; });
}

}  // namespace pivot::app
