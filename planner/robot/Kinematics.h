#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "robot/RobotModel.h"

// Kinematics of a RobotModel on a floating base.
//
// The base is the root link's pose in the world. Velocities are stacked as
//   [ v_base (3), w_base (3), qdot (dof) ]
// where v_base is the linear velocity of the root link's origin and w_base its angular velocity,
// both in world coordinates, and qdot follows the model's q order (RobotModel::jointNames()).
// Every Jacobian below has these 6 + dof columns and world-frame rows.

namespace pivot {

/// Columns of the floating base in every Jacobian, before the joint columns.
inline constexpr int kBaseColumns = 6;

/// Rows: linear velocity of a point (3) then angular velocity of its link (3), world frame.
using FrameJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;
/// Rows: linear velocity of the centre of mass, world frame.
using ComJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// World pose of every link (indexed like model.links()) for the base pose and joint positions q
/// (size dof()). Throws std::invalid_argument when q has the wrong size.
std::vector<Eigen::Isometry3d> forwardKinematics(const RobotModel& model,
                                                 const Eigen::Isometry3d& base,
                                                 const Eigen::VectorXd& q);
/// Same, into `linkPoses` (resized when needed), so a loop can reuse its storage.
void forwardKinematics(const RobotModel& model, const Eigen::Isometry3d& base,
                       const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& linkPoses);

/// Jacobian of the point `pointInLink` (in the frame of link `link`) for the poses from
/// forwardKinematics: J * [v_base; w_base; qdot] = [point velocity; link angular velocity], both
/// in the world frame. Columns of joints that do not move the link are zero.
FrameJacobian frameJacobian(const RobotModel& model,
                            const std::vector<Eigen::Isometry3d>& linkPoses, int link,
                            const Eigen::Vector3d& pointInLink);
/// Same, into `jacobian` (resized to 6 x (6 + dof) when needed).
void frameJacobian(const RobotModel& model, const std::vector<Eigen::Isometry3d>& linkPoses,
                   int link, const Eigen::Vector3d& pointInLink, FrameJacobian& jacobian);

/// Centre of mass of the whole robot in the world; the root's origin for a massless model.
Eigen::Vector3d centerOfMass(const RobotModel& model,
                             const std::vector<Eigen::Isometry3d>& linkPoses);

/// Jacobian of the centre of mass, 3 x (6 + dof), columns as above; zero for a massless model.
ComJacobian comJacobian(const RobotModel& model, const std::vector<Eigen::Isometry3d>& linkPoses);
/// Same, into `jacobian` (resized when needed).
void comJacobian(const RobotModel& model, const std::vector<Eigen::Isometry3d>& linkPoses,
                 ComJacobian& jacobian);

}  // namespace pivot
