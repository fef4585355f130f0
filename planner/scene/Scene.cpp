#include "scene/Scene.h"

#include <numbers>

namespace pivot {

std::array<BoxObstacle, 4> boundsWalls(const Bounds& b) {
  const double t = 1.0, h = 10.0;
  const double w = b.xmax - b.xmin, d = b.ymax - b.ymin;
  const double cx = (b.xmin + b.xmax) / 2.0, cy = (b.ymin + b.ymax) / 2.0;
  return {{
      {cx, b.ymin - t / 2.0, w + 2 * t, t, 0.0, h},
      {cx, b.ymax + t / 2.0, w + 2 * t, t, 0.0, h},
      {b.xmin - t / 2.0, cy, t, d + 2 * t, 0.0, h},
      {b.xmax + t / 2.0, cy, t, d + 2 * t, 0.0, h},
  }};
}

std::vector<Pose2> faceGrasps(double sx, double sy, const RobotSpec& robot) {
  const double reach = robot.grasp_gap + robot.depth / 2.0;
  const double pi = std::numbers::pi;
  return {
      {sx / 2.0 + reach, 0.0, pi},          // +x face, facing -x
      {0.0, sy / 2.0 + reach, -pi / 2.0},   // +y face, facing -y
      {-(sx / 2.0 + reach), 0.0, 0.0},      // -x face, facing +x
      {0.0, -(sy / 2.0 + reach), pi / 2.0}  // -y face, facing +y
  };
}

Rect holdingFootprint(const RobotSpec& robot) {
  return {{robot.grasp_gap / 2.0, 0.0, 0.0}, robot.depth + robot.grasp_gap, robot.width};
}

Rect walkingFootprint(const RobotSpec& robot) {
  return {{0.0, 0.0, 0.0}, robot.depth, robot.width};
}

Pose2 edgeInRobotFrame(const RobotSpec& robot) {
  return {robot.depth / 2.0 + robot.grasp_gap, 0.0, 0.0};
}

Pose2 robotPoseForGrasp(const Scene& scene, const Pose2& object, int grasp) {
  return compose(object, scene.grasps.at(static_cast<std::size_t>(grasp)));
}

Pose2 edgePoseForGrasp(const Scene& scene, const Pose2& object, int grasp) {
  return compose(robotPoseForGrasp(scene, object, grasp), edgeInRobotFrame(scene.robot));
}

Pose2 objectPoseFromEdge(const Scene& scene, const Pose2& edge, int grasp) {
  const Pose2 edgeInObject =
      compose(scene.grasps.at(static_cast<std::size_t>(grasp)), edgeInRobotFrame(scene.robot));
  return compose(edge, inverse(edgeInObject));
}

}  // namespace pivot
