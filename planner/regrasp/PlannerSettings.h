#pragma once

#include <bitset>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "plan/MotionTime.h"
#include "regrasp/WalkRoadmap.h"
#include "scene/Scene.h"
#include "settings/SettingsTable.h"

namespace pivot {

/// Which parts of the method run: the full method with our additions, the paper's method
/// without them, diffusion without the visibility preprocessing, or the roadmaps without
/// diffusion.
enum class PlannerMethod { Full, Paper, DiffusionOnly, PrmOnly };

struct MethodInfo {
  PlannerMethod method;
  const char* name;
  const char* description;
};
/// Every method, in the order `--planner list` shows them.
std::span<const MethodInfo> plannerMethods();
const char* methodName(PlannerMethod method);
std::optional<PlannerMethod> findMethod(std::string_view name);
/// "full, paper, ...": the methods' names, for messages.
std::string methodNames();

/// What the full method adds to the paper's (docs/planner.md, "Additions to the paper"). Each
/// can be turned off alone; `paper` turns them all off.
enum class Addition {
  GapCrossings,      ///< every gap between obstacles tried as a crossing first
  PassageCrossings,  ///< narrow samples tried as straight crossings (visibility, diffusion)
  TurnedCrossings,   ///< each crossing also with the box turned round
  NarrowSampling,    ///< half the box samples and diffusion targets from bridge tests
  NearGuards,        ///< visibility tried only against guards within visibility_radius
  VisibilityCap,     ///< the visibility PRM also ends at visibility_max_nodes
  ObjectEdges,       ///< grasp nodes first linked to their object roadmap neighbours
  WalkRound,         ///< a short walk round the box before the walking roadmap is asked
  DropRegrasps,      ///< after a path is found, transfers that keep one grasp further
  ReplanTransfers,   ///< the optimizer plans each transfer again, keeps the shorter
  MoveRegrasps,      ///< the optimizer moves each regrasp along the box path
  Reachability,      ///< a quick proof that the box cannot reach the goal
  MotionTime,        ///< the search weighs seconds of motion (else metres travelled)
};
inline constexpr int kAdditionCount = 13;

struct AdditionInfo {
  Addition addition;
  const char* name;
  const char* description;
};
std::span<const AdditionInfo> plannerAdditions();
const char* additionName(Addition addition);
std::optional<Addition> findAddition(std::string_view name);
/// "gap-crossings, passage-crossings, ...": the additions' names, for messages.
std::string additionNames();

/// Settings of one planning run; the scene's `planner` section supplies seed, time limit and
/// turning radius. Defaults are documented in docs/planner.md.
struct RegraspSettings {
  PlannerMethod method = PlannerMethod::Full;
  /// Additions turned off (method Paper turns off every one).
  std::bitset<kAdditionCount> without;
  bool uses(Addition a) const {
    return method != PlannerMethod::Paper && !without.test(static_cast<std::size_t>(a));
  }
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
  /// Guards and connectors at most (critical nodes, on their edges, do not count).
  int visibility_max_nodes = 100;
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

/// The numbers of RegraspSettings a run may change, declared once (docs/planner.md, "Settings
/// and defaults"): the scene's `planner` section, `pivot plan --NAME`, the GUI's planner panel.
/// The seed and time limit are the scene's own; method, additions and `optimize` have their own
/// options.
std::span<const Setting<RegraspSettings>> regraspSettingsTable();

/// The settings a scene asks for: its seed and time limit, and the table's settings its
/// `planner` section writes ("planner": {"visibility_stop": 300}), over RegraspSettings'
/// defaults. Throws InputError "scene.json: planner.visibility_stop: must be ...".
RegraspSettings sceneRegraspSettings(const Scene& scene);

}  // namespace pivot
