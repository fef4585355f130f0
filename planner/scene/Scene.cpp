#include "scene/Scene.h"

#include <numbers>

namespace pivot {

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
