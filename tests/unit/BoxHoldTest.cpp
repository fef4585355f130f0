// The quasi-static hold of the box (motion/BoxHold): forces checked against the equilibrium of
// the box's moments, and the ZMP of a robot pressing on it against the moment balance.
#include <gtest/gtest.h>

#include <cmath>

#include "motion/BoxHold.h"

namespace pivot {
namespace {

const Eigen::Vector3d kSize(0.5, 0.5, 0.7);
constexpr double kMass = 10.0, kG = 9.81;

// The box resting on the floor, turned by `tilt` about the bottom edge at x = +0.25.
Eigen::Isometry3d tiltedAboutEdge(double tilt) {
  const Eigen::Vector3d edge(0.25, 0.0, 0.0);  // on the floor, under the box's +x bottom edge
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.0, 0.0, kSize.z() / 2);
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  turn.translate(edge);
  turn.rotate(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()));
  turn.translate(-edge);
  return turn * pose;
}

TEST(BoxHold, NothingToHoldOnAFace) {
  Eigen::Isometry3d flat = Eigen::Isometry3d::Identity();
  flat.translation() = Eigen::Vector3d(1.0, 2.0, kSize.z() / 2);
  EXPECT_LT(holdingForce(flat, kSize, kMass, Eigen::Vector3d(1.2, 2.0, 0.6)).norm(), 1e-9);
}

TEST(BoxHold, CarriesTheWholeWeightInTheAir) {
  Eigen::Isometry3d lifted = Eigen::Isometry3d::Identity();
  lifted.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  const Eigen::Vector3d f = holdingForce(lifted, kSize, kMass, Eigen::Vector3d(0.2, 0.0, 0.6));
  EXPECT_NEAR(f.z(), kMass * kG, 1e-9);
  EXPECT_NEAR(f.head<2>().norm(), 0.0, 1e-9);
}

TEST(BoxHold, BalancesTheWeightAboutTheEdge) {
  for (double tilt : {0.05, 0.1, 0.3}) {
    // The box leans towards +x, onto its +x bottom edge (along y).
    const Eigen::Isometry3d pose = tiltedAboutEdge(tilt);
    const Eigen::Vector3d hands = pose * Eigen::Vector3d(0.2, 0.0, 0.25);
    const Eigen::Vector3d f = holdingForce(pose, kSize, kMass, hands);
    const Eigen::Vector3d worldEdge(0.25, 0.0, 0.0);  // the edge stays where it is
    const Eigen::Vector3d moment =
        (hands - worldEdge).cross(f) +
        (pose.translation() - worldEdge).cross(Eigen::Vector3d(0.0, 0.0, -kMass * kG));
    EXPECT_NEAR(moment.y(), 0.0, 1e-9) << tilt;  // about the edge: balanced
    // The weight would lay the box back flat: the hands pull it towards the edge's side.
    EXPECT_GT(f.x(), 0.0) << tilt;
    // The least force: no part of it along the edge or along the lever.
    EXPECT_NEAR(f.y(), 0.0, 1e-9);
    EXPECT_NEAR(f.dot(hands - worldEdge), 0.0, 1e-9);
  }
}

TEST(BoxHold, BalancesBothAxesOnOneCorner) {
  // Tilted about two axes so that one bottom corner alone touches the floor.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()) *
                   Eigen::AngleAxisd(-0.1, Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  Eigen::Vector3d lowest(0, 0, 1e9);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c = pose.linear() * Eigen::Vector3d((i & 1 ? 0.5 : -0.5) * kSize.x(),
                                                              (i & 2 ? 0.5 : -0.5) * kSize.y(),
                                                              (i & 4 ? 0.5 : -0.5) * kSize.z());
    if (c.z() < lowest.z()) lowest = c;
  }
  pose.translation() = -lowest;  // that corner on the floor at the origin
  const Eigen::Vector3d hands = pose * Eigen::Vector3d(0.2, 0.0, 0.25);
  const Eigen::Vector3d f = holdingForce(pose, kSize, kMass, hands);
  const Eigen::Vector3d moment =
      hands.cross(f) + pose.translation().cross(Eigen::Vector3d(0.0, 0.0, -kMass * kG));
  EXPECT_NEAR(moment.x(), 0.0, 1e-9);
  EXPECT_NEAR(moment.y(), 0.0, 1e-9);
}

TEST(BoxHold, ZmpFollowsTheMomentBalance) {
  const double robot = 58.0;
  const std::array<Eigen::Vector3d, 2> hands = {Eigen::Vector3d(0.4, 0.25, 0.6),
                                                Eigen::Vector3d(0.4, -0.25, 0.6)};
  // The hands lift the box and pull it towards the robot (-x): the box pulls them forward and
  // down.
  const Eigen::Vector3d onBox(-30.0, 0.0, 20.0);
  const Eigen::Vector2d cart(0.02, 0.0);
  const Eigen::Vector2d p = zmpWithHands(cart, robot, hands, onBox);
  // About p, the floor's reaction has no moment: gravity at the cart-table ZMP and the box's
  // push back on the hands cancel.
  double my = robot * kG * (cart.x() - p.x());
  for (const Eigen::Vector3d& h : hands) {
    const Eigen::Vector3d f = -onBox / 2.0;
    my += h.z() * f.x() - (h.x() - p.x()) * f.z();
  }
  EXPECT_NEAR(my, 0.0, 1e-9);
  // Pulled towards the box and pushed down by it, the robot's ZMP moves towards the box.
  EXPECT_GT(p.x(), cart.x() + 0.01);
  EXPECT_LT((cartZmpFor(p, robot, hands, onBox) - cart).norm(), 1e-12);
}

}  // namespace
}  // namespace pivot
