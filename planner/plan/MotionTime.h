#pragma once

#include "geometry/PlanarPath.h"
#include "plan/Plan.h"

namespace pivot {

/// How long the robot takes to carry out a plan, as the whole-body motion generator makes it:
/// straight-line fits of its segment durations over the reference scenes' motions
/// (docs/planner.md, "Motion time"). The search weighs transfers and regrasps by it, and plans
/// report it (stats `motion_time_s`). A test holds the fit to the generator.
struct MotionTimeModel {
  /// Carrying: pivots and the steps that follow the box, per metre and per radian of the
  /// supporting edge, and each transfer's grasp, tilt, set-down and release.
  double carry_s_per_m = 27.8;
  double carry_s_per_rad = 4.5;
  double transfer_s = 11.8;
  /// Walking alone, per metre and per radian of the walk, and each walk's first and last steps.
  double walk_s_per_m = 7.4;
  double walk_s_per_rad = 0.45;
  double transit_s = 11.0;
  /// Standing still before the first action and after the last.
  double rest_s = 4.0;

  /// What a regrasp adds besides its walk: one more transit and one more transfer.
  double regraspSeconds() const { return transit_s + transfer_s; }
};

/// Distance travelled and turning done by a path's frame.
struct PathExtent {
  double distance = 0.0;  ///< m
  double turning = 0.0;   ///< rad, every turn counted positive
};
PathExtent pathExtent(const PlanarPath& path);

/// Seconds of carrying along an edge path, or walking along a walk, without the fixed parts.
double carrySeconds(const MotionTimeModel& model, const PathExtent& extent);
double walkSeconds(const MotionTimeModel& model, const PathExtent& extent);

/// The whole plan: every segment, measured between its samples, and the rests.
double planMotionSeconds(const Plan& plan, const MotionTimeModel& model = {});

}  // namespace pivot
