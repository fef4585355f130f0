#include "pipeline/PlanningRun.h"

#include <chrono>

#include "plan/MotionTime.h"
#include "plan/PlanValidator.h"

namespace pivot {

PlanningRun runPlanning(RegraspPlanner& planner, const Scene& scene,
                        const RegraspSettings& settings, const std::atomic<bool>* cancel,
                        const RegraspPlanner::ProgressCallback& progress) {
  PlanningRun run;
  run.plan = planner.solve(cancel, progress);
  // The one place the trace is closed, whatever the outcome.
  const auto close = [&] {
    planner.trace().phase(Phase::Done);
    // The whole trace, the optimizer's events included: what the debugger steps through.
    run.plan.stats["trace_events"] = planner.trace().size();
  };
  if (run.plan.status != PlanStatus::Solved) {
    close();
    return run;
  }
  const auto start = std::chrono::steady_clock::now();
  if (settings.optimize) {
    // Its own generator, so optimizing never changes what the planner drew.
    Rng rng(settings.seed ^ 0x9e3779b97f4a7c15ULL);
    OptimizeSettings optimize;
    optimize.clearance = settings.clearance;
    optimize.motion_time = settings.motion_time;
    optimize.drop_regrasps = settings.uses(Addition::DropRegrasps);
    optimize.replan_transfers = settings.uses(Addition::ReplanTransfers);
    optimize.move_regrasps = settings.uses(Addition::MoveRegrasps);
    run.optimization =
        optimizePlan(scene, planner.world(), run.plan, rng, &planner.trace(), optimize);
  }
  const PlanReport check = validatePlan(scene, planner.world(), run.plan);
  if (!check.valid()) {
    run.plan.status = PlanStatus::Failed;
    run.plan.message = "the planner's path failed validation: " + check.violation->describe();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.plan.planning_time_s += seconds;
  run.plan.stats["phase_time_s"]["optimization"] = seconds;
  run.plan.stats["optimized_length_m"] = run.optimization.length_after;
  run.plan.stats["unoptimized_length_m"] = run.optimization.length_before;
  run.plan.stats["shortcuts"] = run.optimization.shortcuts;
  run.plan.stats["merged_regrasps"] = run.optimization.merged_regrasps;
  run.plan.stats["dropped_regrasps"] = run.optimization.dropped_regrasps;
  run.plan.stats["replanned_transfers"] = run.optimization.replanned_transfers;
  run.plan.stats["moved_regrasps"] = run.optimization.moved_regrasps;
  run.plan.stats["motion_time_s"] = planMotionSeconds(run.plan, settings.motion_time);
  const PlanLengths lengths = planLengths(run.plan);
  run.plan.stats["box_path_m"] = lengths.box_m;
  run.plan.stats["walk_m"] = lengths.walk_m;
  close();
  return run;
}

}  // namespace pivot
