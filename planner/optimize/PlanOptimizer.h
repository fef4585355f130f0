#pragma once

#include <string>

#include "collision/CollisionWorld.h"
#include "collision/MotionValidator.h"
#include "geometry/Random.h"
#include "plan/MotionTime.h"
#include "plan/Plan.h"
#include "scene/Scene.h"
#include "trace/Trace.h"

namespace pivot {

struct OptimizeSettings {
  int shortcut_attempts = 40;  ///< random shortcut attempts per segment
  double clearance = 0.01;     ///< kept from the obstacles by shortcuts, m (as the planner's)
  /// Regrasps between two transfers are removed where one of their grasps can carry on.
  bool drop_regrasps = true;
  /// Each transfer is planned again between its ends, kept when shorter.
  bool replan_transfers = true;
  /// Each regrasp is moved along the box path to where the plan takes least motion.
  bool move_regrasps = true;
  /// How the changes are weighed: seconds of robot motion (each must save a second).
  MotionTimeModel motion_time;
};

struct OptimizeReport {
  double length_before = 0.0;  ///< box path plus walks, m
  double length_after = 0.0;
  int shortcuts = 0;
  int merged_regrasps = 0;
  int dropped_regrasps = 0;     ///< replaced by a transfer with one of their two grasps
  int replanned_transfers = 0;  ///< replaced by a shorter transfer between the same ends
  int moved_regrasps = 0;       ///< moved along the box path
  bool kept_original = false;   ///< the optimized plan failed validation and was discarded
};

/// planLengths(plan).total(): what the optimizer shortens and reports.
double planLength(const Plan& plan);

/// Path optimization (paper VI): merges regrasps that change nothing; removes a regrasp where
/// one of its two grasps can carry the box through it (the grasp held before on to the next
/// transfer's end, or the grasp taken there from the previous transfer's start) and that saves
/// robot motion, the walk next to it redone for the grasp kept; moves each regrasp up to 2 m
/// along the box path where that saves motion; shortcuts each transfer by Reeds-Shepp
/// re-steering of its supporting edge and each transit by walking steering around the standing
/// box; then plans each transfer again between its ends (RRT-Connect of its grasp) and keeps
/// the shorter. Every change is validated, and each kind of change is undone when the plan with
/// it fails the plan validator; the result is checked again before it replaces the input.
/// Appends the Optimization phase and an Optimize event per accepted change to `trace`.
OptimizeReport optimizePlan(const Scene& scene, const CollisionWorld& world, Plan& plan, Rng& rng,
                            Trace* trace, const OptimizeSettings& settings = {});

}  // namespace pivot
