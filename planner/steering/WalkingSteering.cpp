#include "steering/WalkingSteering.h"

#include <cmath>

#include "steering/Dubins.h"

namespace pivot {
namespace {

/// The world-frame change from a to b, turning the short way round.
Pose2 linearDelta(const Pose2& a, const Pose2& b) {
  return {b.x - a.x, b.y - a.y, wrapAngle(b.yaw - a.yaw)};
}

/// Walking distance plus the cost of turning in place.
double linearLength(const Pose2& delta, double turnCost) {
  return std::hypot(delta.x, delta.y) + turnCost * std::abs(delta.yaw);
}

}  // namespace

WalkingSteering::WalkingSteering(const WalkingSettings& settings) : settings_(settings) {}

double WalkingSteering::distance(const Pose2& a, const Pose2& b) const {
  // The same arithmetic as path(), without building it: distance() == path().length().
  if (planarDistance(a, b) < settings_.linear_max)
    return linearLength(linearDelta(a, b), settings_.turn_cost);
  return DubinsSteering(settings_.turning_radius).distance(a, b);
}

PlanarPath WalkingSteering::path(const Pose2& a, const Pose2& b) const {
  if (planarDistance(a, b) < settings_.linear_max) return linearPath(a, b);
  return DubinsSteering(settings_.turning_radius).path(a, b);
}

PlanarPath WalkingSteering::linearPath(const Pose2& a, const Pose2& b) const {
  PlanarPath path(a, settings_.turning_radius);
  const Pose2 delta = linearDelta(a, b);
  // A zero-length piece is not appended: the path stays empty.
  path.append({PathPiece::Kind::Linear, linearLength(delta, settings_.turn_cost), true, delta});
  return path;
}

}  // namespace pivot
