// Our Reeds-Shepp (and Dubins) steering against OMPL's, the reference implementation.

#include <gtest/gtest.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "steering/Dubins.h"
#include "steering/ReedsShepp.h"

namespace pivot {
/// Test access to every candidate, to tell ties apart.
struct ReedsSheppInspector {
  static std::vector<ReedsSheppWord> candidates(const ReedsSheppSteering& rs, const Pose2& a,
                                                const Pose2& b) {
    return rs.candidates(a, b);
  }
};
}  // namespace pivot

namespace {

namespace ob = ompl::base;
using pivot::Pose2;
constexpr double kPi = std::numbers::pi;

double tol(double length) {
  return 1e-9 * std::max(1.0, length);
}

/// Two SE(2) states of an OMPL space, set from our poses.
class OmplPair {
 public:
  explicit OmplPair(const ob::StateSpace& space)
      : space_(space), a_(space.allocState()), b_(space.allocState()) {}
  ~OmplPair() {
    space_.freeState(a_);
    space_.freeState(b_);
  }
  OmplPair(const OmplPair&) = delete;
  OmplPair& operator=(const OmplPair&) = delete;

  void set(const Pose2& a, const Pose2& b) {
    auto* sa = a_->as<ob::SE2StateSpace::StateType>();
    auto* sb = b_->as<ob::SE2StateSpace::StateType>();
    sa->setXY(a.x, a.y);
    sa->setYaw(a.yaw);
    sb->setXY(b.x, b.y);
    sb->setYaw(b.yaw);
  }
  const ob::State* a() const { return a_; }
  const ob::State* b() const { return b_; }

 private:
  const ob::StateSpace& space_;
  ob::State* a_;
  ob::State* b_;
};

/// OMPL's path in our notation, normalised as our words are: zero pieces left out, and the
/// pieces either side of one merged when they are alike.
std::string omplText(const ob::ReedsSheppStateSpace::ReedsSheppPath& path) {
  std::string out;
  for (int i = 0; i < 5; ++i) {
    const auto type = path.type_[i];
    if (type == ob::ReedsSheppStateSpace::RS_NOP || !(std::abs(path.length_[i]) > 1e-12)) continue;
    std::string piece;
    piece += type == ob::ReedsSheppStateSpace::RS_LEFT       ? 'L'
             : type == ob::ReedsSheppStateSpace::RS_STRAIGHT ? 'S'
                                                             : 'R';
    piece += path.length_[i] >= 0.0 ? '+' : '-';
    if (!out.ends_with(piece)) out += piece;
  }
  return out;
}

double poseError(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) + std::abs(pivot::wrapAngle(a.yaw - b.yaw));
}

struct Counts {
  int pairs = 0;
  int typesCompared = 0;
};

/// Checks one pair against OMPL: distance, word length, end pose and, unless tied, the type.
void checkPair(const pivot::ReedsSheppSteering& ours, const ob::ReedsSheppStateSpace& ompl,
               OmplPair& states, const Pose2& a, const Pose2& b, Counts& counts) {
  states.set(a, b);
  const double expected = ompl.distance(states.a(), states.b());
  const double d = ours.distance(a, b);
  ++counts.pairs;
  ASSERT_NEAR(d, expected, tol(expected)) << "pair " << counts.pairs;

  const pivot::ReedsSheppWord w = ours.word(a, b);
  ASSERT_NEAR(w.length, expected, tol(expected));
  const pivot::PlanarPath path = ours.path(a, b);
  ASSERT_LT(poseError(path.at(path.length()), b), 1e-9) << w.text();

  // Compare types only where the shortest is unique: no candidate of another word within 1e-9.
  double runnerUp = std::numeric_limits<double>::infinity();
  for (const pivot::ReedsSheppWord& c : pivot::ReedsSheppInspector::candidates(ours, a, b))
    if (c.text() != w.text()) runnerUp = std::min(runnerUp, c.length);
  if (runnerUp - w.length <= tol(w.length)) return;
  ++counts.typesCompared;
  const std::string omplWord = omplText(ompl.reedsShepp(states.a(), states.b()));
  ASSERT_EQ(w.text(), omplWord) << "pair " << counts.pairs << " length " << d;
}

Pose2 randomPose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-5.0, 5.0), yaw(-kPi, kPi);
  return {pos(rng), pos(rng), yaw(rng)};
}

TEST(ReedsSheppOmpl, RandomPairs) {
  const double rho = 0.5;
  const pivot::ReedsSheppSteering ours(rho);
  const ob::ReedsSheppStateSpace ompl(rho);
  OmplPair states(ompl);
  std::mt19937_64 rng(401);
  Counts counts;
  for (int i = 0; i < 100000; ++i) {
    const Pose2 a = randomPose(rng), b = randomPose(rng);
    checkPair(ours, ompl, states, a, b, counts);
    if (HasFatalFailure()) return;
  }
  // Ties are rare for random pairs (mostly C|C|C words, which tie with their mirror image, e.g.
  // L+R-L+ and R-L+R-): the type check must not be vacuous.
  EXPECT_GT(counts.typesCompared, 95000);
}

TEST(ReedsSheppOmpl, ClosePairs) {
  const double rho = 0.5;
  const pivot::ReedsSheppSteering ours(rho);
  const ob::ReedsSheppStateSpace ompl(rho);
  OmplPair states(ompl);
  std::mt19937_64 rng(402);
  Counts counts;
  for (int i = 0; i < 20000; ++i) {
    // Offsets from 1 m down to 1 micrometre, log-uniform.
    const double size = std::pow(10.0, -6.0 * std::uniform_real_distribution<double>(0, 1)(rng));
    std::uniform_real_distribution<double> offset(-size, size);
    const Pose2 a = randomPose(rng);
    const Pose2 b{a.x + offset(rng), a.y + offset(rng),
                  pivot::wrapAngle(a.yaw + 2.0 * offset(rng))};
    checkPair(ours, ompl, states, a, b, counts);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(counts.typesCompared, 15000);
}

TEST(ReedsSheppOmpl, OtherRadius) {
  const double rho = 1.3;
  const pivot::ReedsSheppSteering ours(rho);
  const ob::ReedsSheppStateSpace ompl(rho);
  OmplPair states(ompl);
  std::mt19937_64 rng(403);
  Counts counts;
  for (int i = 0; i < 20000; ++i) {
    const Pose2 a = randomPose(rng), b = randomPose(rng);
    checkPair(ours, ompl, states, a, b, counts);
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(counts.typesCompared, 18000);
}

// Poses on the boundaries between families: straight moves, touching and coinciding circles.
TEST(ReedsSheppOmpl, SpecialConfigurations) {
  const double rho = 0.5;
  const pivot::ReedsSheppSteering ours(rho);
  const ob::ReedsSheppStateSpace ompl(rho);
  OmplPair states(ompl);
  for (const Pose2 start : {Pose2{0.0, 0.0, 0.0}, Pose2{1.5, -2.0, 0.7}}) {
    for (const double yaw : {0.0, kPi / 2, -kPi / 2, kPi, kPi / 3, -2.0})
      for (const double x : {0.0, rho, 2 * rho, -2 * rho, 4 * rho, 1.0, -0.3})
        for (const double y : {0.0, rho, 2 * rho, -2 * rho, 4 * rho, -1.0}) {
          const Pose2 goal = pivot::compose(start, {x, y, yaw});
          states.set(start, goal);
          const double expected = ompl.distance(states.a(), states.b());
          ASSERT_NEAR(ours.distance(start, goal), expected, tol(expected))
              << x << " " << y << " " << yaw;
          ASSERT_NEAR(ours.word(start, goal).length, expected, tol(expected));
          ASSERT_LT(poseError(ours.path(start, goal).end(), goal), 1e-9);
        }
  }
}

TEST(DubinsOmpl, RandomPairs) {
  std::mt19937_64 rng(404);
  for (const double r : {0.3, 1.0}) {
    const pivot::DubinsSteering ours(r);
    const ob::DubinsStateSpace ompl(r);
    OmplPair states(ompl);
    for (int i = 0; i < 20000; ++i) {
      const Pose2 a = randomPose(rng);
      Pose2 b = randomPose(rng);
      if (i % 4 == 0) b = {a.x + 0.1 * b.x, a.y + 0.1 * b.y, b.yaw};  // close: CCC words
      states.set(a, b);
      const double expected = ompl.distance(states.a(), states.b());
      ASSERT_NEAR(ours.distance(a, b), expected, tol(expected)) << i;
    }
  }
}

}  // namespace
