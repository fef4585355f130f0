#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "steering/ReedsShepp.h"

namespace pivot {
/// Test access to every candidate, pruning off.
struct ReedsSheppInspector {
  static std::vector<ReedsSheppWord> candidates(const ReedsSheppSteering& rs, const Pose2& a,
                                                const Pose2& b) {
    return rs.candidates(a, b);
  }
};
}  // namespace pivot

namespace {

using pivot::PathPiece;
using pivot::PlanarPath;
using pivot::Pose2;
using pivot::ReedsSheppSteering;
using pivot::ReedsSheppWord;
using Kind = PathPiece::Kind;
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 0.5;

Pose2 randomPose(std::mt19937_64& rng, double extent = 5.0) {
  std::uniform_real_distribution<double> pos(-extent, extent), yaw(-kPi, kPi);
  return {pos(rng), pos(rng), yaw(rng)};
}

double tol(double length) {
  return 1e-9 * std::max(1.0, length);
}

double poseError(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) + std::abs(pivot::wrapAngle(a.yaw - b.yaw));
}

PlanarPath pathOf(const Pose2& start, const ReedsSheppWord& w, double rho) {
  PlanarPath path(start, rho);
  for (int i = 0; i < w.count; ++i)
    path.append({w.kinds[i], std::abs(w.lengths[i]), w.lengths[i] > 0.0, {}});
  return path;
}

TEST(ReedsSheppProperty, DistanceToItselfIsZero) {
  const ReedsSheppSteering rs(kRho);
  std::mt19937_64 rng(101);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a = randomPose(rng);
    EXPECT_EQ(rs.distance(a, a), 0.0);
    EXPECT_EQ(rs.word(a, a).count, 0);
    EXPECT_EQ(rs.word(a, a).text(), "");
    EXPECT_TRUE(rs.path(a, a).empty());
  }
}

TEST(ReedsSheppProperty, Symmetric) {
  const ReedsSheppSteering rs(kRho);
  std::mt19937_64 rng(102);
  for (int i = 0; i < 20000; ++i) {
    const Pose2 a = randomPose(rng), b = randomPose(rng);
    const double d = rs.distance(a, b);
    ASSERT_NEAR(d, rs.distance(b, a), tol(d)) << i;
  }
}

TEST(ReedsSheppProperty, TriangleInequality) {
  const ReedsSheppSteering rs(kRho);
  std::mt19937_64 rng(103);
  for (int i = 0; i < 20000; ++i) {
    // Some triples close together, where the arc-only families matter.
    const double extent = i % 2 ? 5.0 : 0.6;
    const Pose2 a = randomPose(rng, extent), b = randomPose(rng, extent),
                c = randomPose(rng, extent);
    const double ab = rs.distance(a, b), bc = rs.distance(b, c), ac = rs.distance(a, c);
    ASSERT_LE(ac, ab + bc + tol(ac)) << i;
  }
}

TEST(ReedsSheppProperty, AtLeastTheStraightLineAndTheTurning) {
  const ReedsSheppSteering rs(kRho);
  std::mt19937_64 rng(104);
  for (int i = 0; i < 20000; ++i) {
    const Pose2 a = randomPose(rng, i % 2 ? 5.0 : 0.5), b = randomPose(rng, i % 2 ? 5.0 : 0.5);
    const double d = rs.distance(a, b);
    ASSERT_GE(d, pivot::planarDistance(a, b) - 1e-12);
    ASSERT_GE(d, kRho * pivot::angleDistance(a, b) - 1e-12);
  }
}

TEST(ReedsSheppProperty, KnownPaths) {
  const ReedsSheppSteering rs(kRho);
  const Pose2 o{0.3, -0.2, 0.4};
  const auto check = [&](const Pose2& rel, double length, const char* text) {
    const Pose2 b = pivot::compose(o, rel);
    EXPECT_NEAR(rs.distance(o, b), length, 1e-12) << text;
    const ReedsSheppWord w = rs.word(o, b);
    EXPECT_NEAR(w.length, length, 1e-12) << text;
    if (*text) {
      EXPECT_EQ(w.text(), text);
    }
  };
  check({2.0, 0.0, 0.0}, 2.0, "S+");
  check({-1.5, 0.0, 0.0}, 1.5, "S-");
  // Single arcs up to half a turn are optimal: their length is the turning lower bound.
  check({kRho, kRho, kPi / 2}, kRho * kPi / 2, "L+");
  check({kRho, -kRho, -kPi / 2}, kRho * kPi / 2, "R+");
  check(PlanarPath::advance({}, {Kind::Right, 1.0, false, {}}, kRho, 1.0), 1.0, "R-");
  check(PlanarPath::advance({}, {Kind::Left, 1.2, false, {}}, kRho, 1.2), 1.2, "L-");
  // Half a circle: driving it forward or backward ties.
  check({0.0, 2 * kRho, kPi}, kRho * kPi, "");
}

TEST(ReedsSheppProperty, PathEndsAtTheGoal) {
  std::mt19937_64 rng(105);
  for (const double rho : {0.5, 1.3, 0.05}) {
    const ReedsSheppSteering rs(rho);
    for (int i = 0; i < 10000; ++i) {
      const Pose2 a = randomPose(rng), b = randomPose(rng, i % 3 ? 5.0 : 0.3);
      const double d = rs.distance(a, b);
      const PlanarPath path = rs.path(a, b);
      ASSERT_NEAR(path.length(), d, tol(d));
      ASSERT_DOUBLE_EQ(path.radius(), rho);
      ASSERT_LT(poseError(path.at(path.length()), b), 1e-9) << i << " " << path.word();
      ASSERT_LT(poseError(path.at(0.0), a), 1e-12);
    }
  }
}

TEST(ReedsSheppProperty, PathIsContinuousWithBoundedCurvature) {
  const ReedsSheppSteering rs(kRho);
  std::mt19937_64 rng(106);
  const double ds = 1e-3 * kRho;
  for (int i = 0; i < 200; ++i) {
    const Pose2 a = randomPose(rng), b = randomPose(rng, i % 2 ? 5.0 : 0.5);
    const PlanarPath path = rs.path(a, b);
    Pose2 prev = path.at(0.0);
    std::size_t prevPiece = path.pieceAt(0.0);
    for (double s = ds; s <= path.length(); s += ds) {
      const Pose2 p = path.at(s);
      const std::size_t piece = path.pieceAt(s);
      const double chord = std::hypot(p.x - prev.x, p.y - prev.y);
      // The parameter is arc length: never shorter than the chord, equal to it within a piece.
      ASSERT_LE(chord, ds * (1 + 1e-9)) << i << " s=" << s;
      if (piece == prevPiece) {
        ASSERT_GE(chord, ds * (1 - 1e-6)) << i << " s=" << s;
      }
      // Curvature: heading change per arc length at most 1 / rho.
      ASSERT_LE(std::abs(pivot::wrapAngle(p.yaw - prev.yaw)), ds / kRho * (1 + 1e-9))
          << i << " s=" << s;
      prev = p;
      prevPiece = piece;
    }
  }
}

TEST(ReedsSheppProperty, InvariantUnderRigidMotion) {
  const ReedsSheppSteering rs(kRho);
  std::mt19937_64 rng(107);
  for (int i = 0; i < 10000; ++i) {
    const Pose2 a = randomPose(rng), b = randomPose(rng, i % 2 ? 5.0 : 0.5);
    const Pose2 motion = randomPose(rng, 20.0);
    const Pose2 ma = pivot::compose(motion, a), mb = pivot::compose(motion, b);
    const double d = rs.distance(a, b);
    ASSERT_NEAR(rs.distance(ma, mb), d, tol(d)) << i;
    // The same word, unless another candidate ties within rounding.
    const ReedsSheppWord w = rs.word(a, b), mw = rs.word(ma, mb);
    if (w.text() != mw.text()) {
      EXPECT_NEAR(w.length, mw.length, tol(d)) << w.text() << " vs " << mw.text();
      EXPECT_LT(poseError(pathOf(ma, w, kRho).end(), mb), 1e-9);
    }
  }
}

TEST(ReedsSheppProperty, ScalesWithTheRadius) {
  std::mt19937_64 rng(108);
  const ReedsSheppSteering unit(1.0);
  for (const double rho : {0.2, 0.5, 3.0}) {
    const ReedsSheppSteering rs(rho);
    for (int i = 0; i < 2000; ++i) {
      const Pose2 a = randomPose(rng), b = randomPose(rng);
      const double d = rs.distance(a, b);
      const double scaled =
          rho * unit.distance({a.x / rho, a.y / rho, a.yaw}, {b.x / rho, b.y / rho, b.yaw});
      ASSERT_NEAR(d, scaled, tol(d));
    }
  }
}

TEST(ReedsSheppProperty, WordLengthsSumToTheDistance) {
  const ReedsSheppSteering rs(kRho);
  std::mt19937_64 rng(109);
  const std::regex format("([LSR][+-]){1,5}");
  for (int i = 0; i < 20000; ++i) {
    const Pose2 a = randomPose(rng), b = randomPose(rng, i % 2 ? 5.0 : 0.5);
    const double d = rs.distance(a, b);
    const ReedsSheppWord w = rs.word(a, b);
    ASSERT_GE(w.count, 1);
    ASSERT_LE(w.count, 5);
    double sum = 0.0;
    for (int k = 0; k < w.count; ++k) {
      ASSERT_NE(w.lengths[k], 0.0);
      sum += std::abs(w.lengths[k]);
    }
    ASSERT_NEAR(sum, d, tol(d));
    ASSERT_NEAR(w.length, sum, 1e-12 * std::max(1.0, d));
    ASSERT_TRUE(std::regex_match(w.text(), format)) << w.text();
    ASSERT_EQ(rs.path(a, b).word(), w.text());
  }
}

TEST(ReedsSheppProperty, TextSpellsKindsAndDirections) {
  ReedsSheppWord w;
  w.kinds = {Kind::Left, Kind::Straight, Kind::Right, Kind::Left, Kind::Right};
  w.lengths = {0.5, 1.0, -0.25, -0.1, 0.2};
  w.count = 5;
  EXPECT_EQ(w.text(), "L+S+R-L-R+");
  w.count = 2;
  EXPECT_EQ(w.text(), "L+S+");
}

// Pruning must not change the answer: the shortest of all candidates is distance(), and every
// candidate of every family really drives from a to b.
TEST(ReedsSheppProperty, EveryCandidateReachesTheGoalAndTheShortestIsTheDistance) {
  const ReedsSheppSteering rs(kRho);
  std::mt19937_64 rng(110);
  std::set<std::string> texts;
  for (int i = 0; i < 3000; ++i) {
    const Pose2 a = randomPose(rng), b = randomPose(rng, i % 2 ? 5.0 : 0.5);
    const std::vector<ReedsSheppWord> all = pivot::ReedsSheppInspector::candidates(rs, a, b);
    ASSERT_FALSE(all.empty());
    ASSERT_LE(all.size(), 44u);  // 8 CSC + 8 CCC + 8 CCCC + 16 CCSC + 4 CCSCC formulas
    double shortest = std::numeric_limits<double>::infinity();
    for (const ReedsSheppWord& w : all) {
      ASSERT_LT(poseError(pathOf(a, w, kRho).end(), b), 1e-9) << w.text();
      shortest = std::min(shortest, w.length);
      texts.insert(w.text());
    }
    const double d = rs.distance(a, b);
    ASSERT_NEAR(shortest, d, 1e-12 * std::max(1.0, d));
  }
  // All 48 path types of the paper (and their degenerate forms) occur among the candidates.
  EXPECT_GE(texts.size(), 48u);
}

TEST(ReedsSheppProperty, TinyMovesGiveShortPaths) {
  const ReedsSheppSteering rs(kRho);
  std::mt19937_64 rng(111);
  for (int i = 0; i < 10000; ++i) {
    const double size = std::pow(10.0, -1.0 - 5.0 * (i % 100) / 100.0);
    std::uniform_real_distribution<double> offset(-size, size);
    const Pose2 a = randomPose(rng);
    const Pose2 b{a.x + offset(rng), a.y + offset(rng), pivot::wrapAngle(a.yaw + offset(rng))};
    const double d = rs.distance(a, b);
    // A sideways shift of e costs about sqrt(e rho): the metric is continuous.
    ASSERT_LE(d, 8.0 * std::sqrt(size * kRho)) << i;
    ASSERT_LT(poseError(rs.path(a, b).end(), b), 1e-9) << i;
  }
}

}  // namespace
