#pragma once

#include <optional>
#include <string>

#include "collision/CollisionWorld.h"
#include "plan/Plan.h"
#include "scene/Scene.h"

namespace pivot {

/// Tolerances of the independent plan check.
struct PlanTolerances {
  double max_step_m = 0.02;  ///< largest gap between consecutive samples
  double max_step_rad = 0.02;
  double pose_m = 1e-6;  ///< rigid attachments and continuity
  double pose_rad = 1e-6;
  double slip_m = 1e-5;       ///< sideways motion of the edge frame between two samples
  double clearance_m = 1e-4;  ///< certified clearance between samples
};

/// The first thing wrong with a plan: where and what.
struct PlanViolation {
  int segment = -1;  ///< -1: the plan as a whole
  int sample = -1;
  std::string what;

  std::string describe() const;
};

/// What the check saw.
struct PlanReport {
  std::optional<PlanViolation> violation;
  int transfers = 0;
  int transits = 0;
  int samples = 0;
  double object_path_m = 0.0;  ///< distance the box's centre travels: planLengths().box_m
  double walk_m = 0.0;         ///< distance the robot walks alone

  bool valid() const { return !violation; }
  std::string summary() const;
};

/// Checks a plan against its scene, independently of how it was made: status, start and goal,
/// continuity and sample spacing, collisions of the box, the robot (with its arms while holding)
/// and the bounds, certified between samples; the box standing still during transits; robot
/// and box rigid with a grasp of the scene during transfers; and the edge frame moving like a
/// car (no sideways slip, curvature at most 1/turning radius).
PlanReport validatePlan(const Scene& scene, const CollisionWorld& world, const Plan& plan,
                        const PlanTolerances& tolerances = {});

/// Why `plan` cannot even be drawn over `scene` (a grasp index the scene does not have), or
/// nothing. Weaker than validatePlan: a plan that collides can still be looked at.
std::optional<std::string> planMismatch(const Scene& scene, const Plan& plan);

}  // namespace pivot
