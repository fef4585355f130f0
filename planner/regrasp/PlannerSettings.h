#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include "plan/MotionTime.h"
#include "regrasp/WalkRoadmap.h"

namespace pivot {

/// Which parts of the method run: the full method, diffusion without the visibility
/// preprocessing (the paper's comparison point), or the roadmaps without diffusion.
enum class PlannerMethod { Full, DiffusionOnly, PrmOnly };

const char* methodName(PlannerMethod method);

/// Settings of one planning run; the scene's `planner` section supplies seed, time limit and
/// turning radius. Defaults are documented in docs/planner.md.
struct RegraspSettings {
  PlannerMethod method = PlannerMethod::Full;
  std::uint64_t seed = 1;
  double time_limit_s = 60.0;
  /// Where the time limit's clock starts: the caller's start (reading the scene and building
  /// its world count too), or, when unset, the planner's first step.
  std::optional<std::chrono::steady_clock::time_point> clock_start;
  bool optimize = true;
  /// Every motion the planner makes (and the optimizer's shortcuts) keeps this far from the
  /// obstacles, m: pivoting swings the box about its planned path, and a path that grazes a
  /// wall leaves it no room to.
  double clearance = 0.01;

  // Object visibility PRM.
  int visibility_stop = 200;  ///< stop after this many consecutive samples add no guard
  int visibility_max_nodes = 300;
  double visibility_radius = 4.0;     ///< guards farther than this (planar, m) are not tried
  double critical_resolution = 0.02;  ///< step through blocked stretches of an edge, m

  // Manipulation roadmaps.
  int grasp_neighbors = 8;    ///< connection attempts per new grasp roadmap node
  double grasp_radius = 2.5;  ///< planar radius of those attempts, m

  // Diffusion.
  int diffusion_max_nodes = 4000;
  double diffusion_step = 0.6;    ///< initial extension step, m; tunes itself
  double diffusion_domain = 1.0;  ///< dynamic-domain radius of a node whose extension failed, m

  WalkRoadmapSettings walk;
  /// What the search weighs: seconds of robot motion, a regrasp its walk and grasp changes.
  MotionTimeModel motion_time;
};

}  // namespace pivot
