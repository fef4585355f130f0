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

std::vector<Eigen::Isometry3d> standingLinkPoses(const RobotModel& model) {
  const RobotProfile& profile = profileOf(model);
  std::vector<Eigen::Isometry3d> poses =
      forwardKinematics(model, Eigen::Isometry3d::Identity(), profile.standing);
  const Eigen::Vector3d mid = (poses[static_cast<std::size_t>(profile.soles[0])].translation() +
                               poses[static_cast<std::size_t>(profile.soles[1])].translation()) /
                              2.0;
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  shift.translation() = -mid;
  for (Eigen::Isometry3d& pose : poses) pose = shift * pose;
  return poses;
}

RobotBody standingBody(const RobotModel& model) {
  Eigen::Isometry3d standing = Eigen::Isometry3d::Identity();
  standing.translation().z() = profileOf(model).waist_height;
  return RobotBody(model, forwardKinematics(model, standing, standingPose(model)));
}

}  // namespace pivot
