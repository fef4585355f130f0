// LimbTracking on HRP-2: each limb is the chain from its end up to where it meets another
// limb's; ends already in place leave the joints alone; from a waist moved and turned, the soles
// and hands are brought back to their poses in the world, the other joints untouched and every
// joint within its limits.
#include <gtest/gtest.h>

#include <cmath>

#include "TestFiles.h"
#include "robot/Kinematics.h"
#include "robot/Standing.h"
#include "simulate/LimbTracking.h"

namespace pivot {
namespace {

const RobotModel& hrp2() {
  static const RobotModel model = RobotModel::load(test::sourceFile("assets/hrp2/hrp2.urdf"));
  return model;
}

std::vector<int> ends() {
  const RobotModel& m = hrp2();
  return {m.linkIndex("left_sole"), m.linkIndex("right_sole"), m.linkIndex("left_hand"),
          m.linkIndex("right_hand")};
}

Eigen::Isometry3d standingBase() {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0.0, 0.0, hrp2().profile()->waist_height);
  return base;
}

TEST(LimbTracking, LimbsAreTheChainsUpToWhereTheyMeet) {
  const LimbTracking limbs(hrp2(), ends());
  ASSERT_EQ(limbs.limbs().size(), 4u);
  const char* prefixes[] = {"LLEG_JOINT", "RLEG_JOINT", "LARM_JOINT", "RARM_JOINT"};
  for (std::size_t e = 0; e < 4; ++e) {
    EXPECT_EQ(limbs.limbs()[e].size(), 6u) << prefixes[e];
    for (int j : limbs.limbs()[e])
      EXPECT_EQ(hrp2().jointNames()[static_cast<std::size_t>(j)].rfind(prefixes[e], 0), 0u)
          << hrp2().jointNames()[static_cast<std::size_t>(j)];
  }
}

TEST(LimbTracking, EndsInPlaceLeaveTheJointsAlone) {
  LimbTracking limbs(hrp2(), ends());
  const Eigen::VectorXd start = standingPose(hrp2());
  const Eigen::Isometry3d base = standingBase();
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(hrp2(), base, start);
  std::vector<std::optional<Eigen::Isometry3d>> targets;
  for (int e : ends()) targets.emplace_back(poses[static_cast<std::size_t>(e)]);
  Eigen::VectorXd q = start;
  EXPECT_LT(limbs.reach(base, targets, q), 1e-12);
  EXPECT_LT((q - start).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(LimbTracking, BringsTheEndsBackFromAMovedWaist) {
  LimbTracking limbs(hrp2(), ends());
  const Eigen::VectorXd start = standingPose(hrp2());
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(hrp2(), standingBase(), start);
  std::vector<std::optional<Eigen::Isometry3d>> targets;
  for (int e : ends()) targets.emplace_back(poses[static_cast<std::size_t>(e)]);
  // The waist 3 cm forward, 2 cm to the left and turned by 2 degrees over the same soles.
  Eigen::Isometry3d moved = standingBase();
  moved.pretranslate(Eigen::Vector3d(0.03, 0.02, 0.0));
  moved.rotate(Eigen::AngleAxisd(2.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  Eigen::VectorXd q = start;
  EXPECT_LT(limbs.reach(moved, targets, q), 1e-3);
  const std::vector<Eigen::Isometry3d> after = forwardKinematics(hrp2(), moved, q);
  for (std::size_t e = 0; e < ends().size(); ++e) {
    const Eigen::Isometry3d& want = *targets[e];
    const Eigen::Isometry3d& got = after[static_cast<std::size_t>(ends()[e])];
    // The soles to a tenth of a millimetre; the hanging arms, whose damped steps are shorter
    // near their singular stretch, to a millimetre.
    const bool sole = e < 2;
    EXPECT_LT((got.translation() - want.translation()).norm(), sole ? 1e-4 : 1e-3) << e;
    EXPECT_LT(Eigen::AngleAxisd(got.linear() * want.linear().transpose()).angle(),
              sole ? 1e-3 : 5e-3)
        << e;
  }
  // The legs and arms moved; the chest and head did not; all within their limits.
  EXPECT_GT((q - start).cwiseAbs().maxCoeff(), 0.01);
  for (const RobotJoint& j : hrp2().joints()) {
    if (j.qIndex < 0) continue;
    if (j.name.rfind("CHEST", 0) == 0 || j.name.rfind("HEAD", 0) == 0) {
      EXPECT_EQ(q[j.qIndex], start[j.qIndex]) << j.name;
    }
    if (j.upper > j.lower) {
      EXPECT_GE(q[j.qIndex], j.lower) << j.name;
      EXPECT_LE(q[j.qIndex], j.upper) << j.name;
    }
  }
}

TEST(LimbTracking, LimbsWithoutATargetKeepTheirJoints) {
  LimbTracking limbs(hrp2(), ends());
  const Eigen::VectorXd start = standingPose(hrp2());
  const std::vector<Eigen::Isometry3d> poses = forwardKinematics(hrp2(), standingBase(), start);
  std::vector<std::optional<Eigen::Isometry3d>> targets(4);
  targets[0] = poses[static_cast<std::size_t>(ends()[0])];
  Eigen::Isometry3d moved = standingBase();
  moved.pretranslate(Eigen::Vector3d(0.02, 0.0, 0.0));
  Eigen::VectorXd q = start;
  limbs.reach(moved, targets, q);
  for (std::size_t e = 1; e < 4; ++e)
    for (int j : limbs.limbs()[e]) EXPECT_EQ(q[j], start[j]);
  double moved0 = 0.0;
  for (int j : limbs.limbs()[0]) moved0 = std::max(moved0, std::abs(q[j] - start[j]));
  EXPECT_GT(moved0, 0.01);
}

}  // namespace
}  // namespace pivot
