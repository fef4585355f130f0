#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "collision/CollisionWorld.h"
#include "collision/MotionValidator.h"
#include "geometry/Random.h"
#include "plan/Plan.h"
#include "regrasp/MultiplexedRoadmaps.h"
#include "regrasp/PlannerSettings.h"
#include "regrasp/VisibilityPrm.h"
#include "regrasp/WalkRoadmap.h"
#include "scene/Scene.h"
#include "steering/ReedsShepp.h"
#include "steering/WalkingSteering.h"
#include "trace/Trace.h"

namespace pivot {

/// What the planner is doing, for progress displays.
struct PlannerProgress {
  Phase phase = Phase::Walk;
  int walk_nodes = 0;
  int object_nodes = 0;
  int critical_nodes = 0;
  int grasp_nodes = 0;
  int regrasp_links = 0;
  double elapsed_s = 0.0;
};

/// The regrasp planner of the paper (Fig. 7) as a stepper: each step() does one small unit of
/// work (one walking-roadmap node, one visibility sample, one object configuration multiplexed,
/// one diffusion extension), and every roadmap change goes into the trace. solve() steps until
/// solved, out of time, out of work or cancelled. A solved run's trace is left open for the
/// optimizer (optimize/PlanOptimizer.h), which appends its steps and the final Done phase.
class RegraspPlanner {
 public:
  /// `scene` must outlive the planner. Builds the collision world (may throw InputError).
  RegraspPlanner(const Scene& scene, const RegraspSettings& settings);
  ~RegraspPlanner();

  /// One unit of work; false when finished.
  bool step();
  bool finished() const { return finished_; }

  using ProgressCallback = std::function<void(const PlannerProgress&)>;
  /// Steps until finished, the time limit or `cancel`; returns the plan (solved or not).
  Plan solve(const std::atomic<bool>* cancel = nullptr, const ProgressCallback& progress = {});

  PlannerProgress progress() const;
  const Trace& trace() const { return trace_; }
  Trace& trace() { return trace_; }
  /// The plan as it stands: solved once a path was found (and optimized, if asked).
  Plan plan() const;

  const VisibilityPrm& objectRoadmap() const { return *prm_; }
  const MultiplexedRoadmaps& multiplexed() const { return *roadmaps_; }
  const WalkRoadmap& walkRoadmap() const { return *walk_; }
  const CollisionWorld& world() const { return *world_; }

 private:
  void enter(Phase phase, const std::string& why = "");
  /// The trace's words for why the visibility phase ended.
  std::string visibilityEnd() const;
  void seedObjectNode(int id);
  bool seedPending();
  bool diffuse();
  void trySolve();
  void dropRegrasps();
  void finish(PlanStatus status, const std::string& message);
  double elapsed() const;

  const Scene* scene_;
  RegraspSettings settings_;
  Rng rng_;
  Trace trace_;
  std::unique_ptr<CollisionWorld> world_;
  std::unique_ptr<MotionValidator> validator_;
  ReedsSheppSteering steering_;
  WalkingSteering walking_;
  std::unique_ptr<WalkRoadmap> walk_;
  std::unique_ptr<VisibilityPrm> prm_;
  std::unique_ptr<MultiplexedRoadmaps> roadmaps_;

  Phase phase_ = Phase::Walk;
  bool finished_ = false;
  bool started_ = false;
  int startNode_ = -1, goalNode_ = -1;  ///< in the object roadmap
  std::size_t seedNext_ = 0;            ///< the next object node to multiplex
  std::vector<char> seeded_;            ///< per object node
  std::vector<double> domain_;          ///< per object node: dynamic-domain radius
  double diffusionStep_ = 0.0;
  int diffusionNodes_ = 0;
  int walkFailures_ = 0;

  std::optional<MultiplexedPath> path_;
  Plan plan_;
  std::chrono::steady_clock::time_point startTime_;
  /// solve()'s cancel flag, for the steps that take long by themselves.
  const std::atomic<bool>* cancel_ = nullptr;
  std::vector<std::pair<std::string, double>> phaseTimes_;
  double phaseStart_ = 0.0;
};

}  // namespace pivot
