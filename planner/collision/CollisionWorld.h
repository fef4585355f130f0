#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "collision/Assembly.h"
#include "collision/Footprint.h"
#include "collision/FootprintIndex.h"
#include "collision/Solid.h"
#include "scene/Scene.h"

namespace pivot {

/// How many queries a world has answered; the planner's statistics report them.
struct QueryCounters {
  std::uint64_t collision = 0;
  std::uint64_t distance = 0;
};

/// The static obstacles of a scene (boxes, meshes, and walls just outside the bounds) and queries
/// of moving assemblies against them. Planning sees every obstacle through its footprint (the
/// floor area its geometry covers within the planning bodies' height band), with exact planar
/// queries whatever the obstacle's kind; FCL answers what is truly 3D (a robot's links), its
/// meshes built on the first such query. One world per thread: queries update the counters.
class CollisionWorld {
 public:
  /// Name that queries report for the walls around the bounds.
  static constexpr const char* kBoundsName = "bounds";

  /// Builds the obstacles' footprints; throws InputError when a mesh cannot be read.
  explicit CollisionWorld(const Scene& scene);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  /// True when any part of `a` placed at `frame` touches an obstacle (or `also`, if given).
  bool collides(const Assembly& a, const Pose2& frame, const PrismPart* also = nullptr) const;
  /// Smallest distance from `a` at `frame` to the obstacles (and `also`); <= 0 when in contact.
  double distance(const Assembly& a, const Pose2& frame, const PrismPart* also = nullptr) const;
  /// Names of the obstacles `a` at `frame` touches, in scene order ("bounds" last).
  std::vector<std::string> obstaclesHit(const Assembly& a, const Pose2& frame) const;

  /// Name of an obstacle (scene order, "bounds" last) that the solid touches in 3D; empty when
  /// it touches none. For bodies that leave the floor, such as a robot's links.
  std::string obstacleTouching(const Solid& solid) const;

  /// Name of the obstacle nearest to `a` at `frame` ("the box" for `also`), for messages.
  std::string nearestObstacle(const Assembly& a, const Pose2& frame,
                              const PrismPart* also = nullptr) const;

  /// Each obstacle's footprint in scene order, then the four walls around the bounds.
  const std::vector<Footprint>& footprints() const;
  /// All footprints' edges, for planar geometry such as the passages between obstacles.
  const FootprintIndex& footprintIndex() const;

  const QueryCounters& counters() const { return counters_; }
  void resetCounters() { counters_ = {}; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  mutable QueryCounters counters_;
};

}  // namespace pivot
