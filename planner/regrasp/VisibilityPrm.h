#pragma once

#include <vector>

#include "collision/Assembly.h"
#include "collision/CollisionWorld.h"
#include "collision/MotionValidator.h"
#include "geometry/Random.h"
#include "regrasp/ConfigurationSampler.h"
#include "regrasp/PlannerSettings.h"
#include "roadmap/PlanarGrid.h"
#include "roadmap/Roadmap.h"
#include "scene/Scene.h"
#include "steering/ReedsShepp.h"
#include "trace/Trace.h"

namespace pivot {

/// The object roadmap (paper III, Fig. 3 and 4): a visibility PRM of the box alone in SE(2) with
/// Reeds-Shepp steering. A sample that sees no guard becomes a guard; one that sees guards of two
/// or more components becomes a connector and joins them; others are dropped. Before a
/// connector's edge goes in, it is checked again with the robot of each grasp attached: the ends
/// of the stretches where the robot is free become critical nodes, the candidate regrasp places.
/// A sample from the narrow-passage sampler is first tried as a passage crossing: it and two
/// poses just outside the passage along its heading go in with the two straight edges between
/// them (the outer two as guards), since only such aligned triples get a box through a slot;
/// and the same triple with the box turned round, so that either face can lead. Each of these
/// additions to the paper's PRM can be turned off (RegraspSettings::without).
class VisibilityPrm {
 public:
  VisibilityPrm(const Scene& scene, const CollisionWorld& world, const MotionValidator& validator,
                const ReedsSheppSteering& steering, const RegraspSettings& settings, Trace* trace);

  /// Adds a node without visibility tests (start, goal, diffusion nodes); returns its id.
  int addNode(const Pose2& q, NodeKind kind);
  /// Adds an edge along `path` from node a to node b, and the critical nodes on it.
  void addEdge(int a, int b, const PlanarPath& path);

  /// One visibility sample. Returns false once the stop rule holds (no new guard for
  /// settings.visibility_stop samples in a row, a known crossing counting as none), or the cap
  /// on guards and connectors.
  bool step(Rng& rng);
  bool finished() const;
  /// Why step() stopped: "rule" (no new guard in visibility_stop samples), "node cap", or
  /// nullptr while neither holds.
  const char* stopReason() const;
  /// One attempt at a passage crossing (see above), outside the visibility stop rule, its nodes
  /// marked as diffusion nodes; the diffusion phase keeps making them. True when one went in.
  bool samplePassage(Rng& rng);

  /// Nearest nodes by Reeds-Shepp distance among those within `radius` (planar), nearest first.
  std::vector<int> nearest(const Pose2& q, double radius, std::size_t count) const;

  const Roadmap& roadmap() const { return roadmap_; }
  /// Critical nodes in the order they were found.
  const std::vector<int>& criticalNodes() const { return critical_; }
  int consecutiveFailures() const { return failures_; }
  /// Guards and connectors, what the cap counts.
  int visibilityNodes() const { return visibilityNodes_; }
  const ConfigurationSampler& sampler() const { return sampler_; }

 private:
  enum class Crossing { Added, Known, None };
  bool sees(const Pose2& from, const Pose2& to, PlanarPath* path) const;
  /// `asDiffusion`: the nodes are diffusion nodes, not guards and a connector, and they go in
  /// even where a crossing is known.
  Crossing crossPassage(const Pose2& sample, bool asDiffusion);
  bool knownCrossing(const Pose2& q) const;
  void addCrossing(const Pose2& back, const Pose2& q, const Pose2& ahead, const PlanarPath& in,
                   const PlanarPath& out, bool asDiffusion);
  Pose2 centred(const Pose2& q) const;
  void findGaps();
  void addCriticalNodes(int a, int b, const PlanarPath& path);

  const Scene* scene_;
  const CollisionWorld* world_;
  const MotionValidator* validator_;
  const ReedsSheppSteering* steering_;
  const RegraspSettings* settings_;
  Trace* trace_;
  Assembly box_;
  std::vector<Assembly> heldByGrasp_;  ///< robot + box for each grasp, in the object frame
  ConfigurationSampler sampler_;
  Roadmap roadmap_;
  PlanarGrid grid_;
  std::vector<int> guards_;
  std::vector<int> critical_;
  int failures_ = 0;
  int visibilityNodes_ = 0;       ///< guards and connectors
  std::vector<Pose2> crossings_;  ///< middles of the crossings made by step()
  std::vector<Pose2> gaps_;       ///< passage candidates from the obstacles' geometry
  std::size_t nextGap_ = 0;
};

}  // namespace pivot
