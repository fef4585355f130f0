#include "robot/Hrp2.h"

#include <numbers>

#include "robot/Kinematics.h"
#include "scene/JsonReader.h"

namespace pivot {

std::vector<std::string> hrp2JointNames() {
  std::vector<std::string> names;
  const auto add = [&](const std::string& prefix, int count) {
    for (int i = 0; i < count; ++i) names.push_back(prefix + "_JOINT" + std::to_string(i));
  };
  add("RLEG", 6);
  add("LLEG", 6);
  add("CHEST", 2);
  add("HEAD", 2);
  add("RARM", 7);
  add("LARM", 7);
  return names;
}

Eigen::VectorXd halfSittingPose(const RobotModel& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  for (const std::string& name : hrp2JointNames()) {
    const int joint = model.jointIndex(name);
    if (joint < 0 || model.joints()[joint].qIndex < 0)
      throw InputError("robot model: no movable joint '" + name + "', not an HRP-2 model");
  }
  const auto set = [&](const std::string& name, double degrees) {
    q[model.joints()[model.jointIndex(name)].qIndex] = degrees * std::numbers::pi / 180.0;
  };
  for (const std::string leg : {"RLEG", "LLEG"}) {
    set(leg + "_JOINT2", -26.0);
    set(leg + "_JOINT3", 50.0);
    set(leg + "_JOINT4", -24.0);
  }
  set("RARM_JOINT0", 15.0);
  set("RARM_JOINT1", -10.0);
  set("RARM_JOINT3", -30.0);
  set("LARM_JOINT0", 15.0);
  set("LARM_JOINT1", 10.0);
  set("LARM_JOINT3", -30.0);
  return q;
}

bool hasHrp2Joints(const RobotModel& model) {
  for (const std::string& name : hrp2JointNames())
    if (model.jointIndex(name) < 0) return false;
  return true;
}

RobotBody hrp2Body(const RobotModel& model) {
  Eigen::Isometry3d standing = Eigen::Isometry3d::Identity();
  standing.translation().z() = kHrp2HalfSittingWaistHeight;
  return RobotBody(model, forwardKinematics(model, standing, halfSittingPose(model)));
}

}  // namespace pivot
