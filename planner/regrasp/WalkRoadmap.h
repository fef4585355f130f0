#pragma once

#include <array>
#include <deque>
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
  int nodes = 600;              ///< roadmap size
  int neighbors = 12;           ///< connection attempts per new node (nearest first)
  double connect_radius = 3.0;  ///< no connection is tried beyond this planar distance, m
  /// Links per new node to nodes already in its component (after the first link merged it):
  /// not needed for connectivity, but they give the search shorter detours (PRM*-like).
  int same_component_links = 4;
  /// Roadmap edges only: pairs closer than this (planar, m) whose walking-steering path is
  /// blocked also try the linear (x, y, yaw) path, even beyond the steering's linear_max. In
  /// tight corners a short sideways step succeeds where a forward Dubins curve cannot turn.
  /// Query links use the steering path alone (trying both doubled the cost of the many links
  /// that fail near the box, for little gain). A value <= linear_max turns it off.
  double linear_fallback_max = 1.5;
  /// A node with less clearance than this (m) is in a narrow place (a door, a corridor): the
  /// roadmap then also gets, on each side of it along its heading, the first pose where the
  /// robot has room to turn in place, so the passage is entered and left facing through it.
  /// 0 turns it off.
  double narrow_clearance = 0.1;
  /// The first nodes stand in the scene's doors (passage gaps between obstacle footprints as
  /// wide as the robot to twice that, see passageGaps), facing through, each with its narrow
  /// place's poses on both sides: a door crossed by no random sample would leave the rooms it
  /// joins apart.
  bool door_nodes = true;
  int max_failures = 100;    ///< build() stops after this many grow() failures in a row
  int query_neighbors = 24;  ///< roadmap nodes a query tries to join each of its ends to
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

  /// Adds one node (and its edges); returns false when no free sample was found. The node is a
  /// sample, or a pose queued beside an earlier node in a narrow place. Records the node and
  /// edges in `trace` (roadmap "walk") when given.
  bool grow(Rng& rng, Trace* trace);
  /// Grows to settings.nodes nodes.
  void build(Rng& rng, Trace* trace);

  /// A collision-free walk from a to b with the box standing at `box`, or nothing. Tries the
  /// direct walking steering first, then goes through the roadmap. The ends are usually grasp
  /// poses facing the box: besides joining them to their nearest nodes, the search may step
  /// straight back (or, if that is blocked, sideways) from a, and into b, to where the robot
  /// has room to turn.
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

  // The walking-steering path from `from` to `to` (or, with `fallback`, the linear one),
  // validated against the obstacles and `box`; nothing when blocked.
  std::optional<PlanarPath> walk(const Pose2& from, const Pose2& to, const PrismPart* box,
                                 bool fallback) const;
  // True when a pose along the path, probed every few centimetres, collides.
  bool certainlyBlocked(const PlanarPath& path, const PrismPart* box) const;
  // Up to `count` nodes within connect_radius of q, nearest first (ties by index).
  std::vector<int> nearest(const Pose2& q, int count, int exclude) const;
  // Straight from q in direction `angle` from its heading (its yaw kept), the first pose with
  // room_ clearance from the obstacles (and `box`), before anything blocks the way or
  // linear_max is reached; nothing otherwise.
  std::optional<Pose2> rayToRoom(const Pose2& q, double angle, const PrismPart* box) const;
  // Poses one straight step from a query's end where the robot can turn: behind it, or else
  // to its sides.
  std::vector<Pose2> roomBeside(const Pose2& q, const PrismPart& box) const;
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
  /// Clearance at which the robot can turn in place: its circumradius minus its half depth.
  double room_ = 0.0;
  Roadmap roadmap_;
  /// Door poses, added by the first grow() calls; then poses queued by narrow nodes, oldest first.
  std::deque<Pose2> doors_;
  std::deque<Pose2> pending_;
  /// Per edge id: [0] walked from edge.a to edge.b, [1] from edge.b to edge.a.
  std::vector<std::array<DirectedPath, 2>> edgePaths_;
};

}  // namespace pivot
