#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "robot/Kinematics.h"
#include "robot/RobotModel.h"

namespace pivot {

/// Moves the joint references of a robot's limbs so that each limb's end link reaches a pose in
/// the world from a given root pose (the physics replay: each sole where the robot really
/// stands, or lands, while the body follows the plan carried along with the stance). A limb is
/// the chain of joints from its end link up to the first link that also carries another limb's
/// end (HRP-2's legs: six joints each, up to the waist; its arms: six, up to the chest). Damped
/// least squares on each limb's joints, a few Newton steps from the references.
class LimbTracking {
 public:
  /// `model` must outlive the tracker; `ends`: the limbs' end links.
  LimbTracking(const RobotModel& model, std::vector<int> ends);

  /// Moves the joints of `q` (q order) that belong to limbs with a target towards putting each
  /// limb's end at that pose, for the root at `base`; the other joints keep their values.
  /// Joints stay within their limits. Returns the largest remaining position error, m.
  double reach(const Eigen::Isometry3d& base,
               const std::vector<std::optional<Eigen::Isometry3d>>& targets, Eigen::VectorXd& q);

  /// The q indices of each limb's joints.
  const std::vector<std::vector<int>>& limbs() const { return limbs_; }

 private:
  const RobotModel& model_;
  std::vector<int> ends_;
  std::vector<std::vector<int>> limbs_;
  Eigen::VectorXd lower_, upper_;  // joint limits by q index, infinite where there are none
  std::vector<Eigen::Isometry3d> poses_;
  FrameJacobian jacobian_;
};

}  // namespace pivot
