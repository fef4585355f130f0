#include "robot/Kinematics.h"

#include <stdexcept>
#include <string>

namespace pivot {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

void checkPoses(const RobotModel& model, const std::vector<Eigen::Isometry3d>& linkPoses) {
  if (linkPoses.size() != model.links().size())
    throw std::invalid_argument("kinematics: " + std::to_string(linkPoses.size()) +
                                " link poses for " + std::to_string(model.links().size()) +
                                " links");
}

}  // namespace

void forwardKinematics(const RobotModel& model, const Eigen::Isometry3d& base,
                       const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& linkPoses) {
  if (q.size() != model.dof())
    throw std::invalid_argument("forwardKinematics: q has " + std::to_string(q.size()) +
                                " values for " + std::to_string(model.dof()) + " joints");
  linkPoses.resize(model.links().size());
  linkPoses[0] = base;
  // Joints are in topological order, so a joint's parent pose is always ready.
  for (const RobotJoint& joint : model.joints()) {
    Eigen::Isometry3d pose = linkPoses[joint.parentLink] * joint.origin;
    switch (joint.type) {
      case RobotJoint::Type::Revolute:
      case RobotJoint::Type::Continuous:
        pose.linear() *= Eigen::AngleAxisd(q[joint.qIndex], joint.axis).toRotationMatrix();
        break;
      case RobotJoint::Type::Prismatic:
        pose.translation() += pose.linear() * (joint.axis * q[joint.qIndex]);
        break;
      case RobotJoint::Type::Fixed:
        break;
    }
    linkPoses[joint.childLink] = pose;
  }
}

std::vector<Eigen::Isometry3d> forwardKinematics(const RobotModel& model,
                                                 const Eigen::Isometry3d& base,
                                                 const Eigen::VectorXd& q) {
  std::vector<Eigen::Isometry3d> linkPoses;
  forwardKinematics(model, base, q, linkPoses);
  return linkPoses;
}

void frameJacobian(const RobotModel& model, const std::vector<Eigen::Isometry3d>& linkPoses,
                   int link, const Eigen::Vector3d& pointInLink, FrameJacobian& jacobian) {
  checkPoses(model, linkPoses);
  if (link < 0 || link >= static_cast<int>(model.links().size()))
    throw std::invalid_argument("frameJacobian: no link " + std::to_string(link));
  jacobian.setZero(6, kBaseColumns + model.dof());
  const Eigen::Vector3d point = linkPoses[link] * pointInLink;
  // The point moves with the base as a rigid body: v + w x (point - base origin).
  jacobian.block<3, 3>(0, 0).setIdentity();
  jacobian.block<3, 3>(0, 3) = -skew(point - linkPoses[0].translation());
  jacobian.block<3, 3>(3, 3).setIdentity();
  // Only the joints on the path to the root move the link.
  const std::vector<RobotLink>& links = model.links();
  const std::vector<RobotJoint>& joints = model.joints();
  for (int j = links[link].parentJoint; j >= 0; j = links[joints[j].parentLink].parentJoint) {
    const RobotJoint& joint = joints[j];
    if (joint.qIndex < 0) continue;
    // The joint frame is the child link's frame, and the axis is the same before and after the
    // joint's own motion.
    const Eigen::Isometry3d& frame = linkPoses[joint.childLink];
    const Eigen::Vector3d axis = frame.linear() * joint.axis;
    auto column = jacobian.col(kBaseColumns + joint.qIndex);
    if (joint.type == RobotJoint::Type::Prismatic) {
      column.head<3>() = axis;
    } else {
      column.head<3>() = axis.cross(point - frame.translation());
      column.tail<3>() = axis;
    }
  }
}

FrameJacobian frameJacobian(const RobotModel& model,
                            const std::vector<Eigen::Isometry3d>& linkPoses, int link,
                            const Eigen::Vector3d& pointInLink) {
  FrameJacobian jacobian;
  frameJacobian(model, linkPoses, link, pointInLink, jacobian);
  return jacobian;
}

Eigen::Vector3d centerOfMass(const RobotModel& model,
                             const std::vector<Eigen::Isometry3d>& linkPoses) {
  checkPoses(model, linkPoses);
  if (!(model.totalMass() > 0.0)) return linkPoses[0].translation();
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  const std::vector<RobotLink>& links = model.links();
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].mass > 0.0) weighted += links[i].mass * (linkPoses[i] * links[i].com);
  return weighted / model.totalMass();
}

void comJacobian(const RobotModel& model, const std::vector<Eigen::Isometry3d>& linkPoses,
                 ComJacobian& jacobian) {
  checkPoses(model, linkPoses);
  jacobian.setZero(3, kBaseColumns + model.dof());
  const double totalMass = model.totalMass();
  if (!(totalMass > 0.0)) return;
  const std::vector<RobotLink>& links = model.links();
  const std::vector<RobotJoint>& joints = model.joints();
  // Mass and mass-weighted CoM of each link's subtree, children folded into parents from the
  // leaves up: a joint moves exactly the subtree of its child link, as one rigid body.
  std::vector<Eigen::Vector4d> subtree(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    subtree[i].head<3>() = links[i].mass * (linkPoses[i] * links[i].com);
    subtree[i][3] = links[i].mass;
  }
  for (std::size_t i = links.size() - 1; i > 0; --i)
    subtree[joints[links[i].parentJoint].parentLink] += subtree[i];

  const Eigen::Vector3d com = subtree[0].head<3>() / totalMass;
  jacobian.block<3, 3>(0, 0).setIdentity();
  jacobian.block<3, 3>(0, 3) = -skew(com - linkPoses[0].translation());
  for (const RobotJoint& joint : joints) {
    if (joint.qIndex < 0) continue;
    const Eigen::Isometry3d& frame = linkPoses[joint.childLink];
    const Eigen::Vector3d axis = frame.linear() * joint.axis;
    const Eigen::Vector4d& moved = subtree[joint.childLink];
    auto column = jacobian.col(kBaseColumns + joint.qIndex);
    if (joint.type == RobotJoint::Type::Prismatic)
      column = axis * (moved[3] / totalMass);
    else
      column = axis.cross(moved.head<3>() - moved[3] * frame.translation()) / totalMass;
  }
}

ComJacobian comJacobian(const RobotModel& model, const std::vector<Eigen::Isometry3d>& linkPoses) {
  ComJacobian jacobian;
  comJacobian(model, linkPoses, jacobian);
  return jacobian;
}

}  // namespace pivot
