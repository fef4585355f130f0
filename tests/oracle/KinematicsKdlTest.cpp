// Our forward kinematics and frame Jacobians against orocos KDL's, the reference implementation,
// on chains of the URDFs read by kdl_parser.

#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <algorithm>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/Random.h"
#include "robot/Kinematics.h"
#include "robot/RobotModel.h"

namespace pivot {
namespace {

std::filesystem::path asset(const std::string& relative) {
  return std::filesystem::path(PIVOT_SOURCE_DIR) / relative;
}

struct Differences {
  double pose = 0.0;
  double jacobian = 0.0;
};

// Records the largest differences in the test's XML report.
void record(const Differences& d) {
  std::ostringstream pose, jacobian;
  pose << std::scientific << d.pose;
  jacobian << std::scientific << d.jacobian;
  testing::Test::RecordProperty("max_pose_difference", pose.str());
  testing::Test::RecordProperty("max_jacobian_difference", jacobian.str());
}

// Compares every chain root -> tip on `samples` random configurations within the limits.
Differences compareWithKdl(const std::filesystem::path& urdf, const std::vector<std::string>& tips,
                           int samples) {
  const RobotModel model = RobotModel::load(urdf);
  KDL::Tree tree;
  EXPECT_TRUE(kdl_parser::treeFromFile(urdf.string(), tree)) << urdf;
  Differences worst;
  Rng rng(2024);
  for (const std::string& tip : tips) {
    KDL::Chain chain;
    EXPECT_TRUE(tree.getChain(model.rootLink().name, tip, chain)) << tip;
    const int tipLink = model.linkIndex(tip);
    EXPECT_GE(tipLink, 0) << tip;
    if (tipLink < 0) continue;
    // Our q index of each KDL chain joint, in chain order.
    std::vector<int> qIndexOfChainJoint;
    for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
      const KDL::Joint& joint = chain.getSegment(s).getJoint();
      if (joint.getType() == KDL::Joint::Fixed) continue;
      const int j = model.jointIndex(joint.getName());
      EXPECT_GE(j, 0) << joint.getName();
      qIndexOfChainJoint.push_back(j < 0 ? 0 : model.joints()[j].qIndex);
    }
    EXPECT_EQ(qIndexOfChainJoint.size(), chain.getNrOfJoints());
    EXPECT_GT(chain.getNrOfJoints(), 0u) << tip;

    // How far the tip gets from its first sampled position: the samples must move it.
    double spread = 0.0;
    std::optional<Eigen::Vector3d> firstTip;
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::ChainJntToJacSolver jacobianSolver(chain);
    for (int sample = 0; sample < samples; ++sample) {
      Eigen::VectorXd q(model.dof());
      for (int i = 0; i < model.dof(); ++i)
        q[i] = rng.uniform(std::max(model.lowerLimits()[i], -std::numbers::pi),
                           std::min(model.upperLimits()[i], std::numbers::pi));
      KDL::JntArray kdlQ(chain.getNrOfJoints());
      for (std::size_t k = 0; k < qIndexOfChainJoint.size(); ++k)
        kdlQ(k) = q[qIndexOfChainJoint[k]];

      // KDL's chain starts at the root's frame: compare with the base at identity.
      const auto poses = forwardKinematics(model, Eigen::Isometry3d::Identity(), q);
      const Eigen::Isometry3d& ours = poses[tipLink];
      if (!firstTip) firstTip = ours.translation();
      spread = std::max(spread, (ours.translation() - *firstTip).norm());
      KDL::Frame frame;
      EXPECT_GE(fk.JntToCart(kdlQ, frame), 0);
      for (int r = 0; r < 3; ++r) {
        worst.pose = std::max(worst.pose, std::abs(ours.translation()[r] - frame.p(r)));
        for (int c = 0; c < 3; ++c)
          worst.pose = std::max(worst.pose, std::abs(ours.linear()(r, c) - frame.M(r, c)));
      }

      // KDL: base-frame axes, reference point at the tip frame's origin, rows v then w, as ours.
      KDL::Jacobian kdlJacobian(chain.getNrOfJoints());
      EXPECT_GE(jacobianSolver.JntToJac(kdlQ, kdlJacobian), 0);
      const FrameJacobian jacobian = frameJacobian(model, poses, tipLink, Eigen::Vector3d::Zero());
      for (std::size_t k = 0; k < qIndexOfChainJoint.size(); ++k) {
        const auto column = jacobian.col(kBaseColumns + qIndexOfChainJoint[k]);
        for (int r = 0; r < 6; ++r)
          worst.jacobian = std::max(worst.jacobian, std::abs(column[r] - kdlJacobian(r, k)));
      }
      // Our columns of joints off the chain are zero.
      Eigen::VectorXd onChain = Eigen::VectorXd::Zero(model.dof());
      for (int index : qIndexOfChainJoint) onChain[index] = 1.0;
      for (int i = 0; i < model.dof(); ++i)
        EXPECT_TRUE(onChain[i] != 0.0 || jacobian.col(kBaseColumns + i).isZero(0.0))
            << model.jointNames()[i];
    }
    EXPECT_GT(spread, 0.1) << tip;
  }
  return worst;
}

TEST(KinematicsKdl, TestArmMatchesKdl) {
  const Differences d =
      compareWithKdl(asset("assets/robots/test_arm.urdf"), {"tool", "slider"}, 100);
  record(d);
  EXPECT_LT(d.pose, 1e-9);
  EXPECT_LT(d.jacobian, 1e-9);
}

TEST(KinematicsKdl, Hrp2MatchesKdl) {
  const Differences d = compareWithKdl(asset("assets/hrp2/hrp2.urdf"),
                                       {"left_sole", "right_sole", "left_hand", "right_hand"}, 100);
  record(d);
  EXPECT_LT(d.pose, 1e-9);
  EXPECT_LT(d.jacobian, 1e-9);
}

}  // namespace
}  // namespace pivot
