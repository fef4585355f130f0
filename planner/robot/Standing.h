#pragma once

#include <vector>

#include <Eigen/Core>

#include "robot/RobotBody.h"
#include "robot/RobotModel.h"

namespace pivot {

/// The model's profile. Throws InputError "URDF: the robot has no profile ..." when it has none:
/// the whole-body motion and its checks need one (RobotProfile).
const RobotProfile& profileOf(const RobotModel& model);

/// The standing posture of the model's profile, as q. Throws like profileOf.
Eigen::VectorXd standingPose(const RobotModel& model);

/// The link poses of the robot standing in its profile's posture, its soles' centres on the
/// floor on either side of the origin, facing x. Throws like profileOf.
std::vector<Eigen::Isometry3d> standingLinkPoses(const RobotModel& model);

/// The robot's collision shapes, with the pairs that touch while it stands exempt from
/// self-contact. Throws like profileOf.
RobotBody standingBody(const RobotModel& model);

}  // namespace pivot
