#include "robot/Standing.h"

#include <array>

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
  const Eigen::VectorXd& q = profileOf(model).standing;
  return forwardKinematics(model, standingBase(model, q, {0.0, 0.0, 0.0}), q);
}

Eigen::VectorXd standingConfiguration(const RobotModel& model) {
  if (model.profile()) return model.profile()->standing;
  return Eigen::VectorXd::Zero(model.dof())
      .cwiseMax(model.lowerLimits())
      .cwiseMin(model.upperLimits());
}

Eigen::VectorXd configurationByName(const RobotModel& model, const std::vector<std::string>& names,
                                    const Eigen::VectorXd& values,
                                    const Eigen::VectorXd& fallback) {
  Eigen::VectorXd q = fallback;
  const auto& ours = model.jointNames();
  for (std::size_t i = 0; i < names.size() && static_cast<Eigen::Index>(i) < values.size(); ++i)
    for (std::size_t k = 0; k < ours.size(); ++k)
      if (ours[k] == names[i])
        q[static_cast<Eigen::Index>(k)] = values[static_cast<Eigen::Index>(i)];
  return q;
}

Eigen::Isometry3d standingBase(const RobotModel& model, const Eigen::VectorXd& q,
                               const Pose2& floor) {
  Eigen::Isometry3d place = Eigen::Isometry3d::Identity();
  place.translate(Eigen::Vector3d(floor.x, floor.y, 0.0));
  place.rotate(Eigen::AngleAxisd(floor.yaw, Eigen::Vector3d::UnitZ()));
  if (!model.profile()) return place;
  // Where the soles are with the root at the origin: move their midpoint to the floor pose.
  const std::array<int, 2>& soles = model.profile()->soles;
  const auto poses = forwardKinematics(model, Eigen::Isometry3d::Identity(), q);
  const Eigen::Vector3d mid = (poses[static_cast<std::size_t>(soles[0])].translation() +
                               poses[static_cast<std::size_t>(soles[1])].translation()) /
                              2.0;
  return place * Eigen::Translation3d(-mid);
}

RobotBody standingBody(const RobotModel& model) {
  Eigen::Isometry3d standing = Eigen::Isometry3d::Identity();
  standing.translation().z() = profileOf(model).waist_height;
  return RobotBody(model, forwardKinematics(model, standing, standingPose(model)));
}

}  // namespace pivot
