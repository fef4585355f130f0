// Footsteps along robot paths (forwards, sideways, backwards, turning in place) within HRP-2's
// step limits, never crossing the feet; swing-foot trajectories; support polygons.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "motion/FootstepPlanner.h"

namespace pivot {
namespace {

// Robot poses every centimetre (or hundredth of a radian) from `a` to `b`.
std::vector<Pose2> line(const Pose2& a, const Pose2& b) {
  const int n = std::max(
      1, static_cast<int>(std::ceil(std::max(planarDistance(a, b), angleDistance(a, b)) / 0.01)));
  std::vector<Pose2> path;
  for (int i = 0; i <= n; ++i) path.push_back(interpolateLinear(a, b, static_cast<double>(i) / n));
  return path;
}

// Every step is allowed from where the other foot stands, feet alternate, and the walk ends
// standing at the path's last pose.
void expectValidWalk(const FootstepPlan& plan, const Stance& start, const Pose2& end,
                     const FootstepSettings& s) {
  ASSERT_TRUE(plan.ok) << plan.message;
  Stance feet = start;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const Footstep& step = plan.steps[i];
    SCOPED_TRACE("step " + std::to_string(i));
    EXPECT_EQ(step.from, feet.foot(step.foot));
    std::string why;
    EXPECT_TRUE(stepAllowed(feet.foot(otherFoot(step.foot)), step.foot, step.to, s, &why)) << why;
    if (i > 0) {
      EXPECT_NE(step.foot, plan.steps[i - 1].foot);
    }
    feet.foot(step.foot) = step.to;
  }
  const Stance goal = stanceAt(end, s);
  EXPECT_LT(planarDistance(feet.left, goal.left), 1e-6);
  EXPECT_LT(planarDistance(feet.right, goal.right), 1e-6);
  EXPECT_LT(angleDistance(feet.left, goal.left), 1e-6);
  EXPECT_EQ(plan.end.left, feet.left);
  EXPECT_EQ(plan.end.right, feet.right);
}

TEST(Footsteps, StraightWalkTakesStepsOfAtMostAQuarterMetre) {
  const FootstepSettings s;
  const Pose2 a{0.0, 0.0, 0.3}, b = compose(a, {2.0, 0.0, 0.0});
  const Stance start = stanceAt(a, s);
  const FootstepPlan plan = stepsAlong(start, line(a, b), s);
  expectValidWalk(plan, start, b, s);
  // 2 m at 0.25 m per step: 8 steps and one to bring the feet together (plus the first half).
  EXPECT_GE(plan.steps.size(), 9u);
  EXPECT_LE(plan.steps.size(), 10u);
  for (std::size_t i = 1; i < plan.steps.size(); ++i) {
    const Footstep& step = plan.steps[i];
    const Pose2 ahead = relative(plan.steps[i - 1].to, step.to);
    EXPECT_LE(ahead.x, s.max_forward + 1e-9);
    EXPECT_GE(ahead.x, 0.0);
    EXPECT_NEAR(std::abs(ahead.y), s.step_width, 1e-6);  // walking straight: nominal width
  }
}

TEST(Footsteps, SidewaysStartsWithTheLeadingFootAndBackwardsTakesShortSteps) {
  const FootstepSettings s;
  const Pose2 a{1.0, 1.0, 0.0};
  const Stance start = stanceAt(a, s);
  const Pose2 left = compose(a, {0.0, 0.5, 0.0});
  const FootstepPlan side = stepsAlong(start, line(a, left), s);
  expectValidWalk(side, start, left, s);
  ASSERT_FALSE(side.steps.empty());
  EXPECT_EQ(side.steps.front().foot, Foot::Left);

  const Pose2 back = compose(a, {-0.6, 0.0, 0.0});
  const FootstepPlan backwards = stepsAlong(start, line(a, back), s);
  expectValidWalk(backwards, start, back, s);
  EXPECT_GE(backwards.steps.size(), 5u);  // 0.6 m at 0.15 m a step
}

TEST(Footsteps, TurnInPlaceTurnsAtMostPointThreeRadiansAStep) {
  const FootstepSettings s;
  const Pose2 a{0.0, 0.0, 0.0}, b{0.0, 0.0, std::numbers::pi / 2};
  const Stance start = stanceAt(a, s);
  const FootstepPlan plan = stepsTo(start, b, s);
  expectValidWalk(plan, start, b, s);
  Stance feet = start;
  for (const Footstep& step : plan.steps) {
    feet.foot(step.foot) = step.to;
    EXPECT_LE(angleDistance(feet.left, feet.right), s.max_turn + 1e-9);
  }
  EXPECT_GE(plan.steps.size(), 6u);  // pi/2 at 0.3 rad between the feet
}

TEST(Footsteps, FeetAlreadyThereTakeNoStep) {
  const FootstepSettings s;
  const Pose2 a{2.0, -1.0, 1.0};
  const FootstepPlan plan = stepsTo(stanceAt(a, s), a, s);
  ASSERT_TRUE(plan.ok) << plan.message;
  EXPECT_TRUE(plan.steps.empty());
}

TEST(Footsteps, StepsThatCrossOrOverreachAreRefused) {
  const FootstepSettings s;
  const Pose2 right{0.0, -0.095, 0.0};
  std::string why;
  EXPECT_TRUE(stepAllowed(right, Foot::Left, {0.2, 0.095, 0.0}, s, &why)) << why;
  EXPECT_FALSE(stepAllowed(right, Foot::Left, {0.0, -0.2, 0.0}, s, &why));  // crossing over
  EXPECT_NE(why.find("apart"), std::string::npos) << why;
  EXPECT_FALSE(stepAllowed(right, Foot::Left, {0.3, 0.095, 0.0}, s, &why));
  EXPECT_NE(why.find("forward"), std::string::npos) << why;
  EXPECT_FALSE(stepAllowed(right, Foot::Left, {-0.2, 0.095, 0.0}, s, &why));
  EXPECT_NE(why.find("backward"), std::string::npos) << why;
  EXPECT_FALSE(stepAllowed(right, Foot::Left, {0.0, 0.095, 0.5}, s, &why));
  EXPECT_NE(why.find("turn"), std::string::npos) << why;
  // Toes turned in far enough to touch the other sole.
  EXPECT_FALSE(stepAllowed(right, Foot::Left, {0.0, 0.075, -0.3}, s, &why));
  EXPECT_NE(why.find("soles"), std::string::npos) << why;
}

TEST(Footsteps, SwingFootRisesAndLandsFlatWithoutSpeed) {
  const FootstepSettings s;
  const Footstep step{Foot::Right, {0.0, -0.095, 0.0}, {0.25, -0.095, 0.2}};
  const Eigen::Isometry3d lift = swingFootPose(step, 0.0, s);
  const Eigen::Isometry3d land = swingFootPose(step, 1.0, s);
  EXPECT_TRUE(lift.isApprox(solePose(step.from), 1e-12));
  EXPECT_TRUE(land.isApprox(solePose(step.to), 1e-12));
  EXPECT_NEAR(swingFootPose(step, 0.5, s).translation().z(), s.swing_height, 1e-12);
  for (double u : {0.1, 0.3, 0.7, 0.9}) {
    const Eigen::Isometry3d p = swingFootPose(step, u, s);
    EXPECT_GT(p.translation().z(), 0.0);
    EXPECT_NEAR(p.linear()(2, 2), 1.0, 1e-12);  // the sole stays parallel to the floor
  }
  // Zero velocity at both ends: a small step in u moves the foot by second order only.
  const double du = 1e-4;
  EXPECT_LT((swingFootPose(step, du, s).translation() - lift.translation()).norm(), 1e-6);
  EXPECT_LT((swingFootPose(step, 1.0 - du, s).translation() - land.translation()).norm(), 1e-6);
}

TEST(Footsteps, SupportPolygonsAndTheirMargins) {
  const FootstepSettings s;
  const Stance feet = stanceAt({0.0, 0.0, 0.0}, s);
  const std::vector<Eigen::Vector2d> both = supportPolygon(feet, true, true, s);
  EXPECT_EQ(both.size(), 4u);  // two soles side by side: one rectangle
  EXPECT_NEAR(polygonMargin(both, {0.0, 0.0}), s.sole_length / 2, 1e-12);
  const std::vector<Eigen::Vector2d> left = supportPolygon(feet, true, false, s);
  EXPECT_NEAR(polygonMargin(left, {0.0, 0.095}), s.sole_width / 2, 1e-12);
  EXPECT_NEAR(polygonMargin(left, {0.0, 0.0}), -(0.095 - s.sole_width / 2), 1e-12);
  EXPECT_NEAR(polygonMargin(left, {0.2, 0.095}), -(0.2 - s.sole_length / 2), 1e-12);
  // One foot ahead: the hull is a hexagon.
  Stance staggered = feet;
  staggered.left.x = 0.2;
  EXPECT_EQ(supportPolygon(staggered, true, true, s).size(), 6u);
}

}  // namespace
}  // namespace pivot
