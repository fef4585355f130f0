#include "geometry/PlanarPath.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "plan/MotionTime.h"

namespace {

using pivot::PathPiece;
using pivot::PlanarPath;
using pivot::Pose2;
using Kind = PathPiece::Kind;
constexpr double kPi = std::numbers::pi;

void expectPoseNear(const Pose2& actual, const Pose2& expected, double tol) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
  EXPECT_NEAR(pivot::wrapAngle(actual.yaw - expected.yaw), 0.0, tol);
}

PathPiece piece(Kind kind, double length, bool forward = true) {
  return {kind, length, forward, {}};
}

/// Rotates p about centre c by angle a: an arc computed without PlanarPath's formulas.
Pose2 rotateAbout(const Pose2& p, double cx, double cy, double a) {
  const double dx = p.x - cx, dy = p.y - cy;
  return {cx + std::cos(a) * dx - std::sin(a) * dy, cy + std::sin(a) * dx + std::cos(a) * dy,
          pivot::wrapAngle(p.yaw + a)};
}

TEST(PlanarPathTest, AdvanceQuarterArcsFromTheOrigin) {
  const Pose2 o;
  expectPoseNear(PlanarPath::advance(o, piece(Kind::Left, kPi / 2), 1.0, kPi / 2),
                 {1.0, 1.0, kPi / 2}, 1e-12);
  expectPoseNear(PlanarPath::advance(o, piece(Kind::Right, kPi / 2), 1.0, kPi / 2),
                 {1.0, -1.0, -kPi / 2}, 1e-12);
  // Backing up with the wheels turned left swings the heading clockwise.
  expectPoseNear(PlanarPath::advance(o, piece(Kind::Left, kPi / 2, false), 1.0, kPi / 2),
                 {-1.0, 1.0, -kPi / 2}, 1e-12);
  expectPoseNear(PlanarPath::advance(o, piece(Kind::Right, kPi / 2, false), 1.0, kPi / 2),
                 {-1.0, -1.0, kPi / 2}, 1e-12);
  // Half a circle of radius 2 to the left ends 4 m to the left, facing back.
  expectPoseNear(PlanarPath::advance(o, piece(Kind::Left, 2 * kPi), 2.0, 2 * kPi), {0.0, 4.0, kPi},
                 1e-12);
}

TEST(PlanarPathTest, AdvanceStraight) {
  const Pose2 from{1.0, 2.0, 0.3};
  expectPoseNear(PlanarPath::advance(from, piece(Kind::Straight, 5.0), 7.0, 1.5),
                 {1.0 + 1.5 * std::cos(0.3), 2.0 + 1.5 * std::sin(0.3), 0.3}, 1e-12);
  expectPoseNear(PlanarPath::advance(from, piece(Kind::Straight, 5.0, false), 7.0, 1.5),
                 {1.0 - 1.5 * std::cos(0.3), 2.0 - 1.5 * std::sin(0.3), 0.3}, 1e-12);
}

TEST(PlanarPathTest, AdvanceArcsRotateAboutTheTurningCentre) {
  const Pose2 from{1.0, 2.0, 0.3};
  const double r = 0.7, s = 1.9;
  // The left centre is r to the left of the heading, the right centre r to the right.
  const double lx = from.x - r * std::sin(from.yaw), ly = from.y + r * std::cos(from.yaw);
  const double rx = from.x + r * std::sin(from.yaw), ry = from.y - r * std::cos(from.yaw);
  expectPoseNear(PlanarPath::advance(from, piece(Kind::Left, 3.0), r, s),
                 rotateAbout(from, lx, ly, s / r), 1e-12);
  expectPoseNear(PlanarPath::advance(from, piece(Kind::Left, 3.0, false), r, s),
                 rotateAbout(from, lx, ly, -s / r), 1e-12);
  expectPoseNear(PlanarPath::advance(from, piece(Kind::Right, 3.0), r, s),
                 rotateAbout(from, rx, ry, -s / r), 1e-12);
  expectPoseNear(PlanarPath::advance(from, piece(Kind::Right, 3.0, false), r, s),
                 rotateAbout(from, rx, ry, s / r), 1e-12);
}

TEST(PlanarPathTest, AdvanceLinearInterpolates) {
  PathPiece p{Kind::Linear, 4.0, true, {1.0, -2.0, 0.8}};
  const Pose2 from{1.0, 1.0, 3.0};
  expectPoseNear(PlanarPath::advance(from, p, 1.0, 0.0), from, 1e-12);
  expectPoseNear(PlanarPath::advance(from, p, 1.0, 1.0), {1.25, 0.5, 3.2}, 1e-12);
  // Wraps past pi.
  expectPoseNear(PlanarPath::advance(from, p, 1.0, 4.0), {2.0, -1.0, 3.8 - 2 * kPi}, 1e-12);
}

PlanarPath samplePath() {
  PlanarPath path({1.0, -1.0, 0.5}, 0.5);
  path.append(piece(Kind::Straight, 1.0));
  path.append(piece(Kind::Left, 2.0));
  path.append(piece(Kind::Right, 0.5, false));
  return path;
}

TEST(PlanarPathTest, AppendChainsPieces) {
  const PlanarPath path = samplePath();
  ASSERT_EQ(path.pieces().size(), 3u);
  EXPECT_DOUBLE_EQ(path.length(), 3.5);
  EXPECT_DOUBLE_EQ(path.radius(), 0.5);
  Pose2 expected = path.start();
  for (const PathPiece& p : path.pieces())
    expected = PlanarPath::advance(expected, p, 0.5, p.length);
  expectPoseNear(path.end(), expected, 1e-12);
  expectPoseNear(path.at(1.0), PlanarPath::advance(path.start(), path.pieces()[0], 0.5, 1.0),
                 1e-12);
  // at() clamps.
  expectPoseNear(path.at(-1.0), path.start(), 0.0);
  expectPoseNear(path.at(100.0), path.end(), 1e-12);
}

TEST(PlanarPathTest, ZeroLengthPiecesAreSkipped) {
  PlanarPath path({0.0, 0.0, 0.0}, 1.0);
  path.append(piece(Kind::Left, 0.0));
  path.append(piece(Kind::Straight, -1.0));
  EXPECT_TRUE(path.empty());
  EXPECT_EQ(path.length(), 0.0);
  EXPECT_EQ(path.word(), "");
  expectPoseNear(path.end(), path.start(), 0.0);
  expectPoseNear(path.at(0.3), path.start(), 0.0);
  double local = -1.0;
  EXPECT_EQ(path.pieceAt(0.3, &local), 0u);
  EXPECT_EQ(local, 0.0);
}

TEST(PlanarPathTest, PieceAtFindsThePieceAndLocalOffset) {
  const PlanarPath path = samplePath();
  double local = -1.0;
  EXPECT_EQ(path.pieceAt(0.0, &local), 0u);
  EXPECT_DOUBLE_EQ(local, 0.0);
  EXPECT_EQ(path.pieceAt(0.25, &local), 0u);
  EXPECT_DOUBLE_EQ(local, 0.25);
  EXPECT_EQ(path.pieceAt(1.0, &local), 1u);  // a boundary belongs to the next piece
  EXPECT_DOUBLE_EQ(local, 0.0);
  EXPECT_EQ(path.pieceAt(2.9, &local), 1u);
  EXPECT_NEAR(local, 1.9, 1e-12);
  EXPECT_EQ(path.pieceAt(3.25, &local), 2u);
  EXPECT_NEAR(local, 0.25, 1e-12);
  EXPECT_EQ(path.pieceAt(3.5, &local), 2u);
  EXPECT_DOUBLE_EQ(local, 0.5);
  EXPECT_EQ(path.pieceAt(9.0, &local), 2u);  // clamped to the end
  EXPECT_DOUBLE_EQ(local, 0.5);
  EXPECT_EQ(path.pieceAt(-2.0, &local), 0u);
  EXPECT_DOUBLE_EQ(local, 0.0);
}

TEST(PlanarPathTest, AtIsContinuousAcrossPieces) {
  const PlanarPath path = samplePath();
  for (double boundary : {1.0, 3.0}) {
    expectPoseNear(path.at(boundary - 1e-9), path.at(boundary), 1e-8);
    expectPoseNear(path.at(boundary + 1e-9), path.at(boundary), 1e-8);
  }
}

TEST(PlanarPathTest, AppendPathContinuesFromTheEnd) {
  PlanarPath a = samplePath();
  PlanarPath b(a.end(), 0.5);
  b.append(piece(Kind::Straight, 2.0, false));
  b.append(piece(Kind::Left, 1.0, false));
  a.appendPath(b);
  EXPECT_EQ(a.pieces().size(), 5u);
  EXPECT_DOUBLE_EQ(a.length(), 6.5);
  expectPoseNear(a.end(), b.end(), 1e-12);
  EXPECT_EQ(a.word(), "S+L+R-S-L-");
}

TEST(PlanarPathTest, Word) {
  EXPECT_EQ(samplePath().word(), "S+L+R-");
  PlanarPath walk({0.0, 0.0, 0.0}, 0.3);
  walk.append({Kind::Linear, 1.0, true, {0.5, 0.5, 0.1}});
  walk.append(piece(Kind::Right, 0.2));
  EXPECT_EQ(walk.word(), "IR+");
}

TEST(PlanarPathTest, SpeedBoundPerPieceKind) {
  PlanarPath path({0.0, 0.0, 0.0}, 0.25);
  path.append(piece(Kind::Straight, 1.0, false));
  path.append(piece(Kind::Left, 1.0));
  path.append(piece(Kind::Right, 1.0, false));
  path.append({Kind::Linear, 2.0, true, {0.6, -0.8, -1.0}});
  EXPECT_DOUBLE_EQ(path.speedBound(0).linear, 1.0);
  EXPECT_DOUBLE_EQ(path.speedBound(0).angular, 0.0);
  EXPECT_DOUBLE_EQ(path.speedBound(1).linear, 1.0);
  EXPECT_DOUBLE_EQ(path.speedBound(1).angular, 4.0);
  EXPECT_DOUBLE_EQ(path.speedBound(2).angular, 4.0);
  EXPECT_DOUBLE_EQ(path.speedBound(3).linear, 0.5);
  EXPECT_DOUBLE_EQ(path.speedBound(3).angular, 0.5);
  EXPECT_DOUBLE_EQ(path.speedBound().linear, 1.0);
  EXPECT_DOUBLE_EQ(path.speedBound().angular, 4.0);
  EXPECT_THROW(path.speedBound(4), std::out_of_range);
}

TEST(PlanarPathTest, SpeedBoundHoldsAlongThePath) {
  PlanarPath path({0.3, 0.1, -2.0}, 0.4);
  path.append(piece(Kind::Left, 0.9, false));
  path.append({Kind::Linear, 1.3, true, {0.2, -0.7, 2.5}});
  path.append(piece(Kind::Right, 1.1));
  path.append(piece(Kind::Straight, 0.6, false));
  const double ds = 1e-3;
  for (double s = 0.0; s + ds <= path.length(); s += ds) {
    // An interval across a boundary is bounded by the larger of the two pieces' bounds.
    const pivot::SpeedBound b0 = path.speedBound(path.pieceAt(s));
    const pivot::SpeedBound b1 = path.speedBound(path.pieceAt(s + ds));
    const pivot::SpeedBound b{std::max(b0.linear, b1.linear), std::max(b0.angular, b1.angular)};
    const Pose2 p = path.at(s), q = path.at(s + ds);
    EXPECT_LE(std::hypot(q.x - p.x, q.y - p.y), b.linear * ds * (1 + 1e-9) + 1e-12) << s;
    EXPECT_LE(std::abs(pivot::wrapAngle(q.yaw - p.yaw)), b.angular * ds * (1 + 1e-9) + 1e-12) << s;
  }
}

TEST(PlanarPathTest, ArcLengthIsThePathParameter) {
  const PlanarPath path = samplePath();
  const double ds = 1e-4;
  for (double s = 0.0; s + ds <= path.length(); s += 0.01) {
    if (path.pieceAt(s) != path.pieceAt(s + ds)) continue;
    const Pose2 p = path.at(s), q = path.at(s + ds);
    EXPECT_NEAR(std::hypot(q.x - p.x, q.y - p.y), ds, 1e-9) << s;
  }
}

}  // namespace

namespace pivot {
namespace {

TEST(PathExtent, CountsDistanceAndEveryTurnPositive) {
  PlanarPath path({0.0, 0.0, 0.0}, 0.5);
  path.append({PathPiece::Kind::Left, std::numbers::pi / 4, true, {}});      // a quarter turn
  path.append({PathPiece::Kind::Straight, 1.0, false, {}});                  // backwards
  path.append({PathPiece::Kind::Right, std::numbers::pi / 8, false, {}});    // an eighth
  path.append({PathPiece::Kind::Linear, 0.8, true, Pose2{0.3, 0.4, -0.5}});  // sideways, turning
  const PathExtent e = pathExtent(path);
  EXPECT_NEAR(e.distance, std::numbers::pi / 4 + 1.0 + std::numbers::pi / 8 + 0.5, 1e-12);
  EXPECT_NEAR(e.turning, std::numbers::pi / 2 + std::numbers::pi / 4 + 0.5, 1e-12);
}

}  // namespace
}  // namespace pivot
