#pragma once

#include <array>
#include <optional>
#include <vector>

#include "collision/Assembly.h"
#include "collision/CollisionWorld.h"
#include "collision/MotionValidator.h"
#include "geometry/PlanarPath.h"
#include "geometry/Random.h"
#include "regrasp/ConfigurationSampler.h"
#include "roadmap/Roadmap.h"
#include "scene/Scene.h"
#include "steering/WalkingSteering.h"
#include "trace/Trace.h"

namespace pivot {

struct WalkRoadmapSettings {
  int nodes = 400;           ///< roadmap size
  int neighbors = 12;        ///< connection attempts per new node (nearest first)
  double connect_radius = 3.0;  ///< no connection is tried beyond this planar distance, m
  /// Links per new node to nodes already in its component (after the first link merged it):
  /// not needed for connectivity, but they give the search shorter detours (PRM*-like).
  int same_component_links = 2;
  /// Pairs closer than this (planar, m) whose walking-steering path is blocked also try the
  /// linear (x, y, yaw) path, even beyond the steering's linear_max: in tight corners a short
  /// sideways step succeeds where the forward Dubins curve cannot turn. Used for roadmap edges
  /// and query connections alike; a value <= linear_max turns it off.
  double linear_fallback_max = 1.5;
  int max_failures = 100;    ///< build() stops after this many grow() failures in a row
  int query_neighbors = 12;  ///< roadmap nodes a query tries to join each of its ends to
};

/// The robot walking alone among the static obstacles (paper IV): a PRM over robot poses with
/// the walking steering, built once and reused by every regrasp. A query walks from one grasp
/// pose to another around the box standing at some pose: the roadmap's edges were validated
/// against the obstacles when built; only edges that pass near the box are checked against it,
/// lazily, during the search.
class WalkRoadmap {
 public:
  WalkRoadmap(const Scene& scene, const CollisionWorld& world, const MotionValidator& validator,
              const WalkingSteering& steering, WalkRoadmapSettings settings = {});

  /// Adds one node (and its edges); returns false when no free sample was found. Records the
  /// node and edges in `trace` (roadmap "walk") when given.
  bool grow(Rng& rng, Trace* trace);
  /// Grows to settings.nodes nodes.
  void build(Rng& rng, Trace* trace);

  /// A collision-free walk from a to b with the box standing at `box`, or nothing. Tries the
  /// direct walking steering first, then goes through the roadmap.
  std::optional<PlanarPath> query(const Pose2& a, const Pose2& b, const PrismPart& box) const;

  const Roadmap& roadmap() const { return roadmap_; }
  const WalkRoadmapSettings& settings() const { return settings_; }
  /// The validated path of roadmap edge `edge` walked from its end node `from` to the other
  /// (walking is not symmetric, so each direction has its own path).
  const PlanarPath& edgePath(int edge, int from) const;

 private:
  /// A disc holding every point of the robot along a stretch of a path.
  struct Disc {
    double x = 0.0, y = 0.0, r = 0.0;
  };
  /// One direction of an edge: its path and discs covering the robot's sweep along it.
  struct DirectedPath {
    PlanarPath path;
    std::vector<Disc> sweep;
  };

  // The walking-steering path from `from` to `to` (or the linear fallback), validated against
  // the obstacles and `box`; nothing when both are blocked.
  std::optional<PlanarPath> walk(const Pose2& from, const Pose2& to, const PrismPart* box) const;
  // Up to `count` nodes within connect_radius of q, nearest first (ties by index).
  std::vector<int> nearest(const Pose2& q, int count, int exclude) const;
  DirectedPath directed(PlanarPath path) const;
  // False when the robot along `d` certainly stays clear of the box: no check needed.
  bool mayTouch(const DirectedPath& d, const PrismPart& box) const;

  const Scene* scene_;
  const CollisionWorld* world_;
  const MotionValidator* validator_;
  const WalkingSteering* steering_;
  WalkRoadmapSettings settings_;
  Assembly walker_;
  ConfigurationSampler sampler_;
  Roadmap roadmap_;
  /// Per edge id: [0] walked from edge.a to edge.b, [1] from edge.b to edge.a.
  std::vector<std::array<DirectedPath, 2>> edgePaths_;
};

}  // namespace pivot
