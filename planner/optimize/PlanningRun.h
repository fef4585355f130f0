#pragma once

#include <atomic>

#include "optimize/PlanOptimizer.h"
#include "regrasp/RegraspPlanner.h"

namespace pivot {

/// Plans, optimizes (if asked) and validates: the whole of `pivot plan` without the files. A plan
/// that fails the independent validator is never reported as solved.
struct PlanningRun {
  Plan plan;
  OptimizeReport optimization;
};

PlanningRun runPlanning(RegraspPlanner& planner, const Scene& scene,
                        const RegraspSettings& settings, const std::atomic<bool>* cancel = nullptr,
                        const RegraspPlanner::ProgressCallback& progress = {});

}  // namespace pivot
