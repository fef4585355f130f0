#include "regrasp/WalkRound.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace pivot {

std::optional<PlanarPath> walkRoundBox(const Scene& scene, const MotionValidator& validator,
                                       const WalkingSteering& walking, const Pose2& q, int from,
                                       int to, const PrismPart& box) {
  // Step back from the box to a ring where the robot can turn on the spot, walk round the ring
  // facing the box in steps of at most an eighth of a turn, and step in to the other grasp.
  const Pose2& a = scene.grasps[static_cast<std::size_t>(from)];
  const Pose2& b = scene.grasps[static_cast<std::size_t>(to)];
  const double boxRadius = std::hypot(scene.object_sx, scene.object_sy) / 2.0;
  const double robotRadius = std::hypot(scene.robot.depth, scene.robot.width) / 2.0;
  const double ring =
      std::max({std::hypot(a.x, a.y), std::hypot(b.x, b.y), boxRadius + robotRadius}) + 0.05;
  const double start = std::atan2(a.y, a.x), end = std::atan2(b.y, b.x);
  const double sweep = wrapAngle(end - start);
  const Assembly walker = walkingAssembly(scene);
  for (double direction : {1.0, -1.0}) {
    // The short way round first, then the long way.
    const double turn =
        direction > 0 ? sweep
                      : (sweep > 0 ? sweep - 2 * std::numbers::pi : sweep + 2 * std::numbers::pi);
    const int steps =
        std::max(1, static_cast<int>(std::ceil(std::abs(turn) / (std::numbers::pi / 4) - 1e-9)));
    std::vector<Pose2> waypoints{compose(q, a)};
    for (int k = 0; k <= steps; ++k) {
      const double phi = start + turn * k / steps;
      waypoints.push_back(compose(
          q, {ring * std::cos(phi), ring * std::sin(phi), wrapAngle(phi + std::numbers::pi)}));
    }
    waypoints.push_back(compose(q, b));
    PlanarPath walk(waypoints.front(), walking.settings().turning_radius);
    for (std::size_t k = 1; k < waypoints.size(); ++k)
      walk.appendPath(walking.linearPath(waypoints[k - 1], waypoints[k]));
    if (validator.validate(walker, walk, &box)) return walk;
  }
  return std::nullopt;
}

}  // namespace pivot
