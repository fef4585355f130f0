#include "geometry/Pose2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace {

using pivot::Pose2;
constexpr double kPi = std::numbers::pi;

void expectPoseNear(const Pose2& actual, const Pose2& expected, double tol) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
  EXPECT_NEAR(pivot::wrapAngle(actual.yaw - expected.yaw), 0.0, tol);
}

Pose2 randomPose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-10.0, 10.0), yaw(-kPi, kPi);
  return {pos(rng), pos(rng), yaw(rng)};
}

TEST(Pose2Test, WrapAngleKeepsValuesInRange) {
  EXPECT_EQ(pivot::wrapAngle(0.0), 0.0);
  EXPECT_EQ(pivot::wrapAngle(1.0), 1.0);
  EXPECT_EQ(pivot::wrapAngle(-3.0), -3.0);
  EXPECT_EQ(pivot::wrapAngle(kPi), kPi);
}

TEST(Pose2Test, WrapAngleMapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(pivot::wrapAngle(-kPi), kPi);  // -pi is outside (-pi, pi]
  EXPECT_NEAR(pivot::wrapAngle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(pivot::wrapAngle(-1.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(pivot::wrapAngle(1.5 * kPi), -0.5 * kPi, 1e-12);
  EXPECT_NEAR(pivot::wrapAngle(2.0 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(pivot::wrapAngle(-100.0), -100.0 + 32.0 * kPi, 1e-12);

  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> any(-60.0, 60.0);
  for (int i = 0; i < 10000; ++i) {
    const double a = any(rng), w = pivot::wrapAngle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    // Differs from the input by a whole number of turns.
    const double turns = (a - w) / (2.0 * kPi);
    EXPECT_NEAR(turns, std::round(turns), 1e-12) << a;
  }
}

TEST(Pose2Test, ComposeKnownValues) {
  // b is one meter ahead of a, which faces +y.
  expectPoseNear(pivot::compose({1.0, 2.0, kPi / 2}, {1.0, 0.0, 0.0}), {1.0, 3.0, kPi / 2}, 1e-12);
  // One meter to a's left.
  expectPoseNear(pivot::compose({1.0, 2.0, kPi / 2}, {0.0, 1.0, 0.5}), {0.0, 2.0, kPi / 2 + 0.5},
                 1e-12);
  // Yaws add and wrap.
  const Pose2 c = pivot::compose({0.0, 0.0, 3.0}, {0.0, 0.0, 3.0});
  EXPECT_NEAR(c.yaw, 6.0 - 2.0 * kPi, 1e-12);
}

TEST(Pose2Test, InverseUndoesCompose) {
  std::mt19937_64 rng(12);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a = randomPose(rng), b = randomPose(rng);
    expectPoseNear(pivot::compose(pivot::inverse(a), a), {}, 1e-12);
    expectPoseNear(pivot::compose(a, pivot::inverse(a)), {}, 1e-12);
    expectPoseNear(pivot::compose(a, pivot::relative(a, b)), b, 1e-12);
  }
  expectPoseNear(pivot::inverse({1.0, 0.0, kPi / 2}), {0.0, 1.0, -kPi / 2}, 1e-12);
}

TEST(Pose2Test, ComposeIsAssociative) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a = randomPose(rng), b = randomPose(rng), c = randomPose(rng);
    expectPoseNear(pivot::compose(pivot::compose(a, b), c), pivot::compose(a, pivot::compose(b, c)),
                   1e-11);
  }
}

TEST(Pose2Test, RelativeIsInTheFirstFrame) {
  // b is 2 m in front of a, which faces -x.
  expectPoseNear(pivot::relative({1.0, 1.0, kPi}, {-1.0, 1.0, kPi}), {2.0, 0.0, 0.0}, 1e-12);
  // b is to a's right and turned left a quarter.
  expectPoseNear(pivot::relative({0.0, 0.0, 0.0}, {0.0, -1.0, kPi / 2}), {0.0, -1.0, kPi / 2},
                 1e-12);
}

TEST(Pose2Test, Distances) {
  EXPECT_DOUBLE_EQ(pivot::planarDistance({1.0, 1.0, 0.0}, {4.0, 5.0, 2.0}), 5.0);
  // The short way round: from 3 to -3 rad is 2 pi - 6.
  EXPECT_NEAR(pivot::angleDistance({0.0, 0.0, 3.0}, {0.0, 0.0, -3.0}), 2.0 * kPi - 6.0, 1e-12);
  EXPECT_NEAR(pivot::angleDistance({0.0, 0.0, -1.0}, {0.0, 0.0, 1.0}), 2.0, 1e-12);
}

TEST(Pose2Test, InterpolateLinearTurnsTheShortWay) {
  const Pose2 a{0.0, 0.0, 3.0}, b{2.0, -4.0, -3.0};
  expectPoseNear(pivot::interpolateLinear(a, b, 0.0), a, 1e-12);
  expectPoseNear(pivot::interpolateLinear(a, b, 1.0), b, 1e-12);
  const Pose2 mid = pivot::interpolateLinear(a, b, 0.5);
  EXPECT_NEAR(mid.x, 1.0, 1e-12);
  EXPECT_NEAR(mid.y, -2.0, 1e-12);
  EXPECT_NEAR(std::abs(mid.yaw), kPi, 1e-12);  // through pi, not through 0
}

TEST(Pose2Test, Equality) {
  EXPECT_EQ((Pose2{1.0, 2.0, 3.0}), (Pose2{1.0, 2.0, 3.0}));
  EXPECT_NE((Pose2{1.0, 2.0, 3.0}), (Pose2{1.0, 2.0, -3.0}));
}

}  // namespace
