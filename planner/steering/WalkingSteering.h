#pragma once

#include "geometry/PlanarPath.h"
#include "geometry/Pose2.h"

namespace pivot {

/// Settings of the walking steering; defaults are documented in docs/planner.md.
struct WalkingSettings {
  double turning_radius = 0.3;  ///< radius of the smooth forward walk, meters
  double linear_max = 1.0;      ///< moves shorter than this (meters) are linear interpolations
  double turn_cost = 0.3;       ///< meters of path length charged per radian of turning in place
};

/// How the robot walks alone (paper IV): a smooth car-like forward path (Dubins) for longer
/// moves, and a straight interpolation of (x, y, yaw) for short sideways, backward or
/// turning-in-place moves.
class WalkingSteering {
 public:
  explicit WalkingSteering(const WalkingSettings& settings = {});

  const WalkingSettings& settings() const { return settings_; }
  double distance(const Pose2& a, const Pose2& b) const;
  PlanarPath path(const Pose2& a, const Pose2& b) const;
  /// The linear (x, y, yaw) interpolation from a to b as a one-piece path, whatever the distance.
  PlanarPath linearPath(const Pose2& a, const Pose2& b) const;

 private:
  WalkingSettings settings_;
};

}  // namespace pivot
