#pragma once

#include "geometry/PlanarPath.h"
#include "geometry/Pose2.h"

namespace pivot {

/// Exact shortest forward-only paths for a car of turning radius rho (Dubins 1957: LSL, RSR,
/// LSR, RSL, RLR, LRL).
class DubinsSteering {
 public:
  explicit DubinsSteering(double radius);

  double radius() const { return radius_; }
  double distance(const Pose2& a, const Pose2& b) const;
  PlanarPath path(const Pose2& a, const Pose2& b) const;

 private:
  double radius_;
};

}  // namespace pivot
