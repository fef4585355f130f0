// Our exact floor-rectangle distance against FCL's box-box distance on the same prisms.
#include <gtest/gtest.h>

#include <fcl/fcl.h>

#include "collision/RectDistance.h"
#include "geometry/Random.h"

namespace pivot {
namespace {

fcl::CollisionObjectd prism(const Pose2& p, double sx, double sy, double h) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() << p.x, p.y, h / 2.0;
  return fcl::CollisionObjectd(std::make_shared<fcl::Boxd>(sx, sy, h), t);
}

TEST(RectDistance, AgreesWithFcl) {
  Rng rng(11);
  int overlaps = 0;
  for (int i = 0; i < 20000; ++i) {
    const Pose2 pa{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.angle()};
    const Pose2 pb{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.angle()};
    const double ax = rng.uniform(0.01, 1.0), ay = rng.uniform(0.01, 1.0);
    const double bx = rng.uniform(0.01, 1.0), by = rng.uniform(0.01, 1.0);
    const double ours = rectDistance(FloorRect::make(pa, ax, ay), FloorRect::make(pb, bx, by));
    // Prisms of different heights standing on the floor: the floor distance is theirs.
    auto a = prism(pa, ax, ay, rng.uniform(0.1, 2.0));
    auto b = prism(pb, bx, by, rng.uniform(0.1, 2.0));
    fcl::CollisionRequestd creq;
    fcl::CollisionResultd cres;
    fcl::collide(&a, &b, creq, cres);
    EXPECT_EQ(ours == 0.0, cres.isCollision()) << i << ": ours " << ours;
    if (cres.isCollision()) {
      ++overlaps;
      continue;
    }
    fcl::DistanceRequestd dreq;
    fcl::DistanceResultd dres;
    fcl::distance(&a, &b, dreq, dres);
    EXPECT_NEAR(ours, dres.min_distance, 1e-5) << i;  // FCL's GJK stops at about 1e-6
  }
  EXPECT_GT(overlaps, 1000);  // both branches were exercised
  EXPECT_LT(overlaps, 19000);
}

TEST(RectDistance, SimpleCases) {
  const FloorRect a = FloorRect::make({0, 0, 0}, 2, 2);
  EXPECT_DOUBLE_EQ(rectDistance(a, FloorRect::make({3, 0, 0}, 2, 2)), 1.0);
  EXPECT_DOUBLE_EQ(rectDistance(a, FloorRect::make({2, 0, 0}, 2, 2)), 0.0);  // touching
  EXPECT_NEAR(rectDistance(a, FloorRect::make({3, 3, 0}, 2, 2)), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(rectDistance(a, FloorRect::make({3, 0, std::numbers::pi / 4}, 2, 2)),
              2.0 - std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(rectsOverlap(a, FloorRect::make({0.5, 0.5, 1.0}, 0.1, 0.1)));  // inside
}

}  // namespace
}  // namespace pivot
