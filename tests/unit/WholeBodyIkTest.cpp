// The prioritized IK on HRP-2: feet and CoM exact, hands on their points when they can reach,
// higher priorities kept when they cannot, joint limits and speeds respected, the posture back.
#include <gtest/gtest.h>

#include <cmath>

#include "TestFiles.h"
#include "motion/FootstepPlanner.h"
#include "motion/WholeBodyIk.h"
#include "robot/Standing.h"
#include "scene/JsonReader.h"

namespace pivot {
namespace {

const RobotModel& hrp2() {
  static const RobotModel model = RobotModel::load(test::sourceFile("assets/hrp2/hrp2.urdf"));
  return model;
}

struct Robot {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q = standingPose(hrp2());
  Robot() { base.translation() = Eigen::Vector3d(0.0, 0.0, hrp2().profile()->waist_height); }
};

WholeBodyTargets standing(double comHeight) {
  const FootstepSettings s;
  WholeBodyTargets t;
  t.feet = {solePose(footAt({0.0, 0.0, 0.0}, Foot::Left, s)),
            solePose(footAt({0.0, 0.0, 0.0}, Foot::Right, s))};
  t.com = Eigen::Vector3d(0.0, 0.0, comHeight);
  return t;
}

Eigen::VectorXd legsFree() {
  Eigen::VectorXd w = Eigen::VectorXd::Ones(hrp2().dof());
  w.head(12).setZero();  // RLEG, LLEG come first in q
  return w;
}

TEST(WholeBodyIk, FeetAndComExactAndHandsOnReachablePoints) {
  WholeBodyIk ik(hrp2(), standingPose(hrp2()));
  ik.setPostureWeights(legsFree());
  Robot r;
  WholeBodyTargets t = standing(0.74);
  t.hands = {Eigen::Vector3d(0.3, 0.25, 0.6), Eigen::Vector3d(0.3, -0.25, 0.6)};
  t.palm_normals = {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 1, 0)};
  WholeBodyIkReport report;
  for (int i = 0; i < 50; ++i) report = ik.solve(t, r.base, r.q);
  EXPECT_LT(report.feet_error, 1e-9);
  EXPECT_LT(report.com_error, 1e-9);
  EXPECT_LT(report.hand_error[0], 1e-6);
  EXPECT_LT(report.hand_error[1], 1e-6);
  const auto& poses = ik.linkPoses();
  for (int h = 0; h < 2; ++h) {
    const Eigen::Vector3d normal = poses[ik.frameLinks()[2 + h]].linear() * ik.palmNormalInHand(h);
    EXPECT_LT(std::acos(normal.dot(*t.palm_normals[h])), ik.settings().palm_cone + 1e-3);
  }
  // The waist is upright.
  EXPECT_NEAR(r.base.linear()(2, 2), 1.0, 1e-6);
}

TEST(WholeBodyIk, HigherPrioritiesHoldWhenTheHandsCannotReach) {
  WholeBodyIk ik(hrp2(), standingPose(hrp2()));
  ik.setPostureWeights(legsFree());
  Robot r;
  WholeBodyTargets t = standing(0.74);
  t.hands = {Eigen::Vector3d(1.5, 0.25, 0.6), Eigen::Vector3d(1.5, -0.25, 0.6)};
  WholeBodyIkReport report;
  for (int i = 0; i < 100; ++i) report = ik.solve(t, r.base, r.q, 0, 0.01);
  EXPECT_LT(report.feet_error, 1e-9);
  EXPECT_LT(report.com_error, 1e-9);
  EXPECT_GT(report.hand_error[0], 0.3);
  for (int j = 0; j < hrp2().dof(); ++j) {
    EXPECT_GE(r.q[j], hrp2().lowerLimits()[j]);
    EXPECT_LE(r.q[j], hrp2().upperLimits()[j]);
  }
}

TEST(WholeBodyIk, JointsMoveAtMostTheirSpeedPerFrame) {
  WholeBodyIk ik(hrp2(), standingPose(hrp2()));
  ik.setPostureWeights(legsFree());
  Robot r;
  WholeBodyTargets t = standing(0.74);
  ik.solve(t, r.base, r.q, 200);
  // The hands jump 40 cm: they take several frames to get there.
  t.hands = {Eigen::Vector3d(0.35, 0.3, 0.7), Eigen::Vector3d(0.35, -0.3, 0.7)};
  Eigen::VectorXd speed(hrp2().dof());
  for (const RobotJoint& j : hrp2().joints())
    if (j.qIndex >= 0) speed[j.qIndex] = j.velocity;
  const double dt = 0.01;
  WholeBodyIkReport first;
  for (int frame = 0; frame < 100; ++frame) {
    const Eigen::VectorXd before = r.q;
    const WholeBodyIkReport report = ik.solve(t, r.base, r.q, 0, dt);
    if (frame == 0) first = report;
    for (int j = 0; j < hrp2().dof(); ++j)
      EXPECT_LE(std::abs(r.q[j] - before[j]), speed[j] * dt + 1e-12) << hrp2().jointNames()[j];
    // Micrometres at most while the arms swing at full speed towards a target that jumped.
    EXPECT_LT(report.feet_error, 1e-5);
  }
  EXPECT_GT(first.hand_error[0], 0.05);
  const WholeBodyIkReport last = ik.solve(t, r.base, r.q, 0, dt);
  EXPECT_LT(last.hand_error[0], 1e-4);
}

TEST(WholeBodyIk, PostureBringsTheUpperBodyBackWithoutMovingTheFeet) {
  WholeBodyIk ik(hrp2(), standingPose(hrp2()));
  ik.setPostureWeights(legsFree());
  Robot r;
  const int chest = hrp2().joints()[hrp2().jointIndex("CHEST_JOINT1")].qIndex;
  const int shoulder = hrp2().joints()[hrp2().jointIndex("RARM_JOINT0")].qIndex;
  r.q[chest] = 0.5;
  r.q[shoulder] = -1.0;
  const WholeBodyTargets t = standing(0.74);
  WholeBodyIkReport report;
  for (int i = 0; i < 200; ++i) report = ik.solve(t, r.base, r.q);
  EXPECT_NEAR(r.q[chest], 0.0, 1e-3);
  EXPECT_NEAR(r.q[shoulder], standingPose(hrp2())[shoulder], 1e-3);
  EXPECT_LT(report.feet_error, 1e-9);
  EXPECT_LT(report.com_error, 1e-9);
}

TEST(WholeBodyIk, ClearancesKeepLinksOutsideTheirPlanesWithTheHandsStillOnTheirPoints) {
  WholeBodyIk ik(hrp2(), standingPose(hrp2()));
  ik.setPostureWeights(legsFree());
  const int elbow = hrp2().linkIndex("RARM_LINK3");
  const int chest = hrp2().linkIndex("CHEST_LINK1");
  const int wrist = hrp2().linkIndex("LARM_LINK5");
  WholeBodyTargets t = standing(0.74);
  t.hands = {Eigen::Vector3d(0.3, 0.2, 0.6), Eigen::Vector3d(0.3, -0.2, 0.6)};
  t.palm_normals = {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 1, 0)};
  struct Solved {
    WholeBodyIkReport report;
    double elbowOut = 0.0;  // the right elbow's distance from the chest's mid-plane
    double wristHeight = 0.0;
  };
  const auto solve = [&](const WholeBodyTargets& targets) {
    Robot r;
    Solved s;
    for (int i = 0; i < 200; ++i) s.report = ik.solve(targets, r.base, r.q);
    const auto& p = ik.linkPoses();
    s.elbowOut = -(p[chest].inverse() * p[elbow].translation()).y();
    s.wristHeight = p[wrist].translation().z();
    return s;
  };
  const Solved free = solve(t);
  ASSERT_LT(free.elbowOut, 0.26);
  ASSERT_LT(free.wristHeight, 0.68);
  // The right elbow 27 cm out from the chest's mid-plane; the left wrist above 0.70 m, which
  // the palm's cone leaves out of reach: it rises as far as the palm lets it.
  t.clearances = {
      LinkClearance{elbow, chest, Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitY(), 0.27},
      LinkClearance{wrist, -1, Eigen::Vector3d(0.0, 0.0, 0.70), Eigen::Vector3d::UnitZ(), 0.0}};
  const Solved kept = solve(t);
  EXPECT_GT(kept.elbowOut, 0.27 - 1e-3);
  EXPECT_GT(kept.wristHeight, free.wristHeight + 0.005);
  EXPECT_LT(kept.report.hand_error[0], 1e-6);
  EXPECT_LT(kept.report.hand_error[1], 1e-6);
  EXPECT_LT(kept.report.feet_error, 1e-9);
  EXPECT_LT(kept.report.com_error, 1e-9);
}

TEST(WholeBodyIk, NeedsTheSoleAndHandFrames) {
  const RobotModel arm = RobotModel::load(test::sourceFile("assets/robots/test_arm.urdf"));
  EXPECT_THROW(WholeBodyIk ik(arm, Eigen::VectorXd::Zero(arm.dof())), InputError);
}

}  // namespace
}  // namespace pivot
