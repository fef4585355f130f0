#pragma once

#include <atomic>

#include "optimize/PlanOptimizer.h"
#include "regrasp/RegraspPlanner.h"

namespace pivot {

/// Plans, optimizes (if asked), validates and closes the trace: the whole of `pivot plan`
/// without the files, the one stage that runs the others in order. A plan
/// that fails the independent validator is never reported as solved.
struct PlanningRun {
  Plan plan;
  OptimizeReport optimization;
};

PlanningRun runPlanning(RegraspPlanner& planner, const Scene& scene,
                        const RegraspSettings& settings, const std::atomic<bool>* cancel = nullptr,
                        const RegraspPlanner::ProgressCallback& progress = {});

}  // namespace pivot
