#include "steering/Dubins.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <string>

#include "steering/ReedsShepp.h"

namespace {

using pivot::DubinsSteering;
using pivot::PathPiece;
using pivot::PlanarPath;
using pivot::Pose2;
constexpr double kPi = std::numbers::pi;

Pose2 randomPose(std::mt19937_64& rng, double extent = 5.0) {
  std::uniform_real_distribution<double> pos(-extent, extent), yaw(-kPi, kPi);
  return {pos(rng), pos(rng), yaw(rng)};
}

double poseError(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) + std::abs(pivot::wrapAngle(a.yaw - b.yaw));
}

/// The word with directions dropped, e.g. "LSR".
std::string letters(const PlanarPath& path) {
  std::string out;
  for (const PathPiece& p : path.pieces())
    out += p.kind == PathPiece::Kind::Left ? 'L' : p.kind == PathPiece::Kind::Right ? 'R' : 'S';
  return out;
}

TEST(DubinsSteering, EndsAtTheGoalDrivingForwardOnly) {
  std::mt19937_64 rng(201);
  const std::set<std::string> words = {"LSL", "RSR", "LSR", "RSL", "LRL", "RLR"};
  for (const double r : {0.3, 1.0}) {
    const DubinsSteering dubins(r);
    EXPECT_DOUBLE_EQ(dubins.radius(), r);
    for (int i = 0; i < 10000; ++i) {
      const Pose2 a = randomPose(rng), b = randomPose(rng, i % 2 ? 5.0 : 0.5);
      const PlanarPath path = dubins.path(a, b);
      ASSERT_LT(poseError(path.end(), b), 1e-9) << i << " " << path.word();
      ASSERT_LE(path.pieces().size(), 3u);
      for (const PathPiece& p : path.pieces()) {
        ASSERT_TRUE(p.forward);
        ASSERT_NE(p.kind, PathPiece::Kind::Linear);
        if (p.kind != PathPiece::Kind::Straight) {
          ASSERT_LT(p.length, 2 * kPi * r);  // no arc goes full circle
        }
      }
      // Degenerate words (a zero piece dropped) are sub-words of the six.
      const std::string w = letters(path);
      ASSERT_TRUE(std::any_of(words.begin(), words.end(), [&](const std::string& full) {
        return full.find(w) != std::string::npos ||
               (w.size() == 2 && full[0] == w[0] && full[2] == w[1]);
      })) << w;
      ASSERT_EQ(dubins.distance(a, b), path.length());
    }
  }
}

TEST(DubinsSteering, StraightAhead) {
  const DubinsSteering dubins(0.3);
  const Pose2 a{1.0, 2.0, 0.7};
  const Pose2 b = pivot::compose(a, {2.5, 0.0, 0.0});
  EXPECT_NEAR(dubins.distance(a, b), 2.5, 1e-12);
  EXPECT_EQ(dubins.path(a, b).word(), "S+");
  EXPECT_EQ(dubins.distance(a, a), 0.0);
  EXPECT_TRUE(dubins.path(a, a).empty());
}

TEST(DubinsSteering, HalfCircleUTurn) {
  // Turning around onto the lane 2 r to the left is half a circle, pi r: the least turning.
  const double r = 0.4;
  const DubinsSteering dubins(r);
  EXPECT_NEAR(dubins.distance({}, {0.0, 2 * r, kPi}), kPi * r, 1e-12);
  EXPECT_EQ(dubins.path({}, {0.0, 2 * r, kPi}).word(), "L+");
  EXPECT_NEAR(dubins.distance({}, {0.0, -2 * r, kPi}), kPi * r, 1e-12);
  EXPECT_EQ(dubins.path({}, {0.0, -2 * r, kPi}).word(), "R+");
}

TEST(DubinsSteering, TurnAroundOnTheSpot) {
  // Back to the start facing the other way: the left circles of start and goal are 2 r apart,
  // a right circle touches both with its centre at (sqrt(3) r, 0); arcs of 60, 300 and 60
  // degrees: 7 pi r / 3. (L S L would take 3 pi r + 2 r.)
  const double r = 0.5;
  const DubinsSteering dubins(r);
  EXPECT_NEAR(dubins.distance({}, {0.0, 0.0, kPi}), 7.0 * kPi * r / 3.0, 1e-12);
  const std::string w = dubins.path({}, {0.0, 0.0, kPi}).word();
  EXPECT_TRUE(w == "L+R+L+" || w == "R+L+R+") << w;
}

TEST(DubinsSteering, ParallelParkingNeedsAnSShape) {
  // One lane (2 r) to the left, facing the same way, with room ahead: L S R with equal arcs.
  const double r = 1.0;
  const DubinsSteering dubins(r);
  const double ahead = 6.0;
  // Tangent between the circles centred (0, 1) and (6, 1): the circles are 6 apart and the
  // inner tangent has length sqrt(36 - 4) and turns by atan2(2, sqrt(32)) each way.
  const double u = std::sqrt(32.0), t = std::atan2(2.0, u);
  EXPECT_NEAR(dubins.distance({}, {ahead, 2 * r, 0.0}), 2 * t + u, 1e-12);
  EXPECT_EQ(dubins.path({}, {ahead, 2 * r, 0.0}).word(), "L+S+R+");
}

TEST(DubinsSteering, NeverShorterThanReedsShepp) {
  std::mt19937_64 rng(202);
  const DubinsSteering dubins(0.5);
  const pivot::ReedsSheppSteering rs(0.5);
  for (int i = 0; i < 5000; ++i) {
    const Pose2 a = randomPose(rng), b = randomPose(rng, i % 2 ? 5.0 : 0.5);
    const double d = dubins.distance(a, b);
    ASSERT_GE(d, rs.distance(a, b) - 1e-9);
    ASSERT_GE(d, pivot::planarDistance(a, b) - 1e-12);
  }
}

TEST(DubinsSteering, InvariantUnderRigidMotion) {
  std::mt19937_64 rng(203);
  const DubinsSteering dubins(0.3);
  for (int i = 0; i < 5000; ++i) {
    const Pose2 a = randomPose(rng), b = randomPose(rng), m = randomPose(rng, 20.0);
    const double d = dubins.distance(a, b);
    ASSERT_NEAR(dubins.distance(pivot::compose(m, a), pivot::compose(m, b)), d,
                1e-9 * std::max(1.0, d));
  }
}

}  // namespace
