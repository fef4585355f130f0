#include "robot/Standing.h"

#include "error/InputError.h"
#include "robot/Kinematics.h"

namespace pivot {

const RobotProfile& profileOf(const RobotModel& model) {
  if (!model.profile())
    throw InputError(model.source() + ": the robot has no profile: expected " +
                     profileFileFor(model.source()).string() +
                     " (pivot-robot-profile/1, docs/formats.md)");
  return *model.profile();
}

Eigen::VectorXd standingPose(const RobotModel& model) {
  return profileOf(model).standing;
}

RobotBody standingBody(const RobotModel& model) {
  Eigen::Isometry3d standing = Eigen::Isometry3d::Identity();
  standing.translation().z() = profileOf(model).waist_height;
  return RobotBody(model, forwardKinematics(model, standing, standingPose(model)));
}

}  // namespace pivot
