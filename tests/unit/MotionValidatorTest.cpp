#include <gtest/gtest.h>

#include "collision/MotionValidator.h"
#include "scene/SceneJson.h"

namespace pivot {
namespace {

Scene roomWith(const std::vector<BoxObstacle>& boxes) {
  Scene scene;
  scene.bounds = {0, 0, 10, 10};
  recomputeFaceGrasps(scene);
  for (std::size_t i = 0; i < boxes.size(); ++i)
    scene.obstacles.push_back({"box" + std::to_string(i), boxes[i], Json::object()});
  return scene;
}

PlanarPath straight(const Pose2& from, double length) {
  PlanarPath p(from, 0.5);
  p.append({PathPiece::Kind::Straight, length, true, {}});
  return p;
}

PlanarPath linear(const Pose2& a, const Pose2& b) {
  PlanarPath p(a, 0.5);
  PathPiece piece{
      PathPiece::Kind::Linear, 0.0, true, {b.x - a.x, b.y - a.y, wrapAngle(b.yaw - a.yaw)}};
  piece.length = std::hypot(piece.delta.x, piece.delta.y) + std::abs(piece.delta.yaw);
  p.append(piece);
  return p;
}

// The motion's two ends are free and 0.5 m apart with a 1 cm wall between them: sampling at
// a guessed step could miss the wall, certified validation must not.
TEST(MotionValidator, RejectsMotionThroughAThinWall) {
  const Scene scene = roomWith({{5.0, 5.0, 0.01, 2.0, 0.0, 1.0}});
  const CollisionWorld world(scene);
  const MotionValidator validator(world);
  Assembly dot = makeAssembly({{{0, 0, 0}, 0.02, 0.02, 0.5}});
  const Pose2 a{4.75, 5.0, 0.0}, b{5.25, 5.0, 0.0};
  EXPECT_FALSE(world.collides(dot, a));
  EXPECT_FALSE(world.collides(dot, b));
  EXPECT_FALSE(validator.validate(dot, straight(a, 0.5)));
  EXPECT_FALSE(validator.validate(dot, linear(a, b)));
  double contact = -1.0;
  EXPECT_FALSE(validator.validate(dot, linear(a, b), nullptr, &contact));
  EXPECT_GT(contact, 0.2);
  EXPECT_LT(contact, 0.25);
  // The full box too.
  EXPECT_FALSE(validator.validate(objectAssembly(scene), straight({4.5, 5.0, 0.0}, 1.0)));
}

TEST(MotionValidator, AcceptsFreeMotionsAndCountsFewQueries) {
  const Scene scene = roomWith({{5.0, 8.0, 1.0, 1.0, 0.0, 1.0}});
  CollisionWorld world(scene);
  const MotionValidator validator(world);
  EXPECT_TRUE(validator.validate(objectAssembly(scene), straight({1.0, 5.0, 0.0}, 8.0)));
  // Far from everything, conservative advancement takes long steps.
  EXPECT_LT(world.counters().distance, 40u);
}

// Turning in place sweeps the box's corners: the ends can be free while the motion is not.
TEST(MotionValidator, RotationSweepsCorners) {
  const Scene scene = roomWith({{5.0, 5.3, 2.0, 0.05, 0.0, 1.0}});
  const CollisionWorld world(scene);
  const MotionValidator validator(world);
  const Assembly box = objectAssembly(scene);
  const Pose2 a{5.0, 5.0, 0.0}, b{5.0, 5.0, std::numbers::pi / 2};
  EXPECT_FALSE(world.collides(box, a));
  EXPECT_FALSE(world.collides(box, b));
  EXPECT_FALSE(validator.validate(box, linear(a, b)));
}

TEST(MotionValidator, FreeIntervalsEndAtFreeConfigurations) {
  const Scene scene = roomWith({{5.0, 5.0, 0.2, 2.0, 0.0, 1.0}});
  const CollisionWorld world(scene);
  const MotionValidator validator(world);
  const Assembly box = objectAssembly(scene);
  const PlanarPath path = straight({3.0, 5.0, 0.0}, 4.0);
  const auto intervals = validator.freeIntervals(box, path, 0.01);
  ASSERT_EQ(intervals.size(), 2u);
  EXPECT_DOUBLE_EQ(intervals[0].begin, 0.0);
  // The box front meets the wall at x = 4.9 - 0.25 = 4.65, 1.65 m along.
  EXPECT_GT(intervals[0].end, 1.6);
  EXPECT_LT(intervals[0].end, 1.65);
  EXPECT_GT(intervals[1].begin, 2.35);
  EXPECT_LT(intervals[1].begin, 2.4);
  EXPECT_DOUBLE_EQ(intervals[1].end, 4.0);
  for (const PathInterval& i : intervals) {
    EXPECT_GE(world.distance(box, path.at(i.begin)), validator.clearance() - 1e-9);
    EXPECT_GE(world.distance(box, path.at(i.end)), validator.clearance() - 1e-9);
  }
}

TEST(MotionValidator, BlockedStartGivesNoIntervalThere) {
  const Scene scene = roomWith({{3.0, 5.0, 0.5, 0.5, 0.0, 1.0}});
  const CollisionWorld world(scene);
  const MotionValidator validator(world);
  const auto intervals =
      validator.freeIntervals(objectAssembly(scene), straight({3.0, 5.0, 0.0}, 2.0), 0.01);
  ASSERT_EQ(intervals.size(), 1u);
  EXPECT_GT(intervals[0].begin, 0.5);
  EXPECT_FALSE(validator.validate(objectAssembly(scene), straight({3.0, 5.0, 0.0}, 2.0)));
}

}  // namespace
}  // namespace pivot
