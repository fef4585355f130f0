#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "robot/RobotBody.h"
#include "robot/RobotModel.h"

namespace pivot {

/// Height of the waist (root link origin) above the soles' plane in the half-sitting pose, in m.
inline constexpr double kHrp2HalfSittingWaistHeight = 0.6487;

/// The 30 actuated joints of HRP-2 in its own order: RLEG_JOINT0..5, LLEG_JOINT0..5,
/// CHEST_JOINT0..1, HEAD_JOINT0..1, RARM_JOINT0..6, LARM_JOINT0..6 (JOINT6 is the gripper).
std::vector<std::string> hrp2JointNames();

/// Whether the model has every joint of hrp2JointNames (halfSittingPose and hrp2Body work).
bool hasHrp2Joints(const RobotModel& model);

/// HRP-2's half-sitting posture as q for `model`: legs (hip yaw, roll, pitch, knee, ankle pitch,
/// roll) 0, 0, -26, 50, -24, 0 deg; arms shoulder pitch 15, roll -10 (right) / +10 (left),
/// elbow -30 deg; every other joint 0. Throws InputError when the model lacks an HRP-2 joint.
Eigen::VectorXd halfSittingPose(const RobotModel& model);

/// The robot's collision shapes, with the pairs that touch in half-sitting exempt from
/// self-contact. Throws InputError like halfSittingPose.
RobotBody hrp2Body(const RobotModel& model);

}  // namespace pivot
