#include "steering/WalkingSteering.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "steering/Dubins.h"

namespace {

using pivot::PathPiece;
using pivot::PlanarPath;
using pivot::Pose2;
using pivot::WalkingSettings;
using pivot::WalkingSteering;
constexpr double kPi = std::numbers::pi;

double poseError(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) + std::abs(pivot::wrapAngle(a.yaw - b.yaw));
}

TEST(WalkingSteering, DefaultSettings) {
  const WalkingSteering walk;
  EXPECT_DOUBLE_EQ(walk.settings().turning_radius, 0.3);
  EXPECT_DOUBLE_EQ(walk.settings().linear_max, 1.0);
  EXPECT_DOUBLE_EQ(walk.settings().turn_cost, 0.3);
}

TEST(WalkingSteering, ShortMoveIsOneLinearPiece) {
  const WalkingSteering walk;
  // Sideways and backward with a turn: 0.5 m and 1 rad.
  const Pose2 a{1.0, 1.0, 0.2}, b{0.7, 0.6, 1.2};
  const PlanarPath path = walk.path(a, b);
  ASSERT_EQ(path.pieces().size(), 1u);
  const PathPiece& p = path.pieces()[0];
  EXPECT_EQ(p.kind, PathPiece::Kind::Linear);
  EXPECT_EQ(path.word(), "I");
  EXPECT_NEAR(p.delta.x, -0.3, 1e-12);
  EXPECT_NEAR(p.delta.y, -0.4, 1e-12);
  EXPECT_NEAR(p.delta.yaw, 1.0, 1e-12);
  EXPECT_NEAR(p.length, 0.5 + 0.3 * 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(walk.distance(a, b), path.length());
  EXPECT_LT(poseError(path.end(), b), 1e-12);
  EXPECT_LT(poseError(path.at(0.5 * path.length()), pivot::interpolateLinear(a, b, 0.5)), 1e-12);
}

TEST(WalkingSteering, LinearTurnsTheShortWay) {
  const WalkingSteering walk;
  const Pose2 a{0.0, 0.0, 3.0}, b{0.1, 0.0, -3.0};
  const PlanarPath path = walk.path(a, b);
  ASSERT_EQ(path.pieces().size(), 1u);
  EXPECT_NEAR(path.pieces()[0].delta.yaw, 2 * kPi - 6.0, 1e-12);
  EXPECT_NEAR(path.length(), 0.1 + 0.3 * (2 * kPi - 6.0), 1e-12);
  EXPECT_LT(poseError(path.end(), b), 1e-12);
}

TEST(WalkingSteering, TurningInPlaceCostsTurnCost) {
  const WalkingSteering walk;
  const Pose2 a{2.0, -1.0, 0.5}, b{2.0, -1.0, -1.0};
  EXPECT_NEAR(walk.distance(a, b), 0.3 * 1.5, 1e-12);
  const PlanarPath path = walk.path(a, b);
  ASSERT_EQ(path.pieces().size(), 1u);
  EXPECT_LT(poseError(path.end(), b), 1e-12);
  // Linear motion bounds: no translation, 1.5 rad over 0.45 m of path.
  EXPECT_DOUBLE_EQ(path.speedBound(0).linear, 0.0);
  EXPECT_NEAR(path.speedBound(0).angular, 1.5 / 0.45, 1e-12);
}

TEST(WalkingSteering, ZeroMoveIsEmpty) {
  const WalkingSteering walk;
  const Pose2 a{2.0, -1.0, 0.5};
  EXPECT_EQ(walk.distance(a, a), 0.0);
  EXPECT_TRUE(walk.path(a, a).empty());
  EXPECT_EQ(walk.path(a, a).start(), a);
  // With free turning, turning in place has zero length too.
  const WalkingSteering freeTurn({0.3, 1.0, 0.0});
  EXPECT_EQ(freeTurn.distance(a, {2.0, -1.0, 2.0}), 0.0);
  EXPECT_TRUE(freeTurn.path(a, {2.0, -1.0, 2.0}).empty());
}

TEST(WalkingSteering, LongMoveIsForwardDubins) {
  const WalkingSteering walk;
  std::mt19937_64 rng(301);
  std::uniform_real_distribution<double> pos(-5.0, 5.0), yaw(-kPi, kPi);
  const pivot::DubinsSteering dubins(0.3);
  int tested = 0;
  for (int i = 0; i < 2000; ++i) {
    const Pose2 a{pos(rng), pos(rng), yaw(rng)}, b{pos(rng), pos(rng), yaw(rng)};
    if (pivot::planarDistance(a, b) < 1.0) continue;
    ++tested;
    const PlanarPath path = walk.path(a, b);
    ASSERT_DOUBLE_EQ(path.radius(), 0.3);
    for (const PathPiece& p : path.pieces()) {
      ASSERT_TRUE(p.forward);
      ASSERT_NE(p.kind, PathPiece::Kind::Linear);
    }
    ASSERT_LT(poseError(path.end(), b), 1e-9);
    ASSERT_EQ(walk.distance(a, b), path.length());
    ASSERT_EQ(walk.distance(a, b), dubins.distance(a, b));
  }
  EXPECT_GT(tested, 1000);
}

TEST(WalkingSteering, ThresholdIsLinearMax) {
  const WalkingSteering walk({0.5, 2.0, 0.1});
  const Pose2 a{0.0, 0.0, 0.0};
  // Just under 2 m sideways: linear; exactly 2 m: Dubins with radius 0.5.
  EXPECT_EQ(walk.path(a, {0.0, 1.999, 0.0}).word(), "I");
  const PlanarPath dub = walk.path(a, {0.0, 2.0, 0.0});
  EXPECT_NE(dub.word(), "I");
  EXPECT_DOUBLE_EQ(dub.radius(), 0.5);
  EXPECT_NEAR(walk.distance(a, {0.0, 2.0, 0.0}),
              pivot::DubinsSteering(0.5).distance(a, {0.0, 2.0, 0.0}), 0.0);
}

TEST(WalkingSteering, LinearPathWhateverTheDistance) {
  const WalkingSteering walk;
  const Pose2 a{0.0, 0.0, 0.0}, b{3.0, 4.0, kPi / 2};
  const PlanarPath path = walk.linearPath(a, b);
  ASSERT_EQ(path.pieces().size(), 1u);
  EXPECT_EQ(path.pieces()[0].kind, PathPiece::Kind::Linear);
  EXPECT_NEAR(path.length(), 5.0 + 0.3 * kPi / 2, 1e-12);
  EXPECT_LT(poseError(path.end(), b), 1e-12);
}

TEST(WalkingSteering, DistanceIsThePathLength) {
  const WalkingSteering walk;
  std::mt19937_64 rng(302);
  std::uniform_real_distribution<double> pos(-1.5, 1.5), yaw(-kPi, kPi);
  for (int i = 0; i < 5000; ++i) {
    const Pose2 a{pos(rng), pos(rng), yaw(rng)}, b{pos(rng), pos(rng), yaw(rng)};
    const PlanarPath path = walk.path(a, b);
    ASSERT_EQ(walk.distance(a, b), path.length()) << i;
    ASSERT_LT(poseError(path.end(), b), 1e-9) << i;
  }
}

}  // namespace
