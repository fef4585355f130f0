#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/Pose2.h"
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

/// The standing configuration a viewer shows when it has no motion: the profile's standing
/// posture, or, for a model without a profile, every joint at 0 (clamped into its limits).
Eigen::VectorXd standingConfiguration(const RobotModel& model);

/// A configuration in the model's order from values listed under `names` (a motion file's
/// joint_names); joints it does not list keep `fallback`'s values.
Eigen::VectorXd configurationByName(const RobotModel& model, const std::vector<std::string>& names,
                                    const Eigen::VectorXd& values, const Eigen::VectorXd& fallback);

/// The root link's world pose that stands the robot at `floor` (x, y, yaw) with configuration
/// q: its profile's sole frames on the floor and centred on the floor pose; for a model
/// without a profile, the root at the floor pose itself.
Eigen::Isometry3d standingBase(const RobotModel& model, const Eigen::VectorXd& q,
                               const Pose2& floor);

/// The robot's collision shapes, with the pairs that touch while it stands exempt from
/// self-contact. Throws like profileOf.
RobotBody standingBody(const RobotModel& model);

}  // namespace pivot
