#include <gtest/gtest.h>

#include "TestFiles.h"
#include "collision/CollisionWorld.h"
#include "scene/SceneJson.h"

namespace pivot {
namespace {

Scene roomWith(const std::vector<BoxObstacle>& boxes) {
  Scene scene;
  scene.name = "room";
  scene.bounds = {0, 0, 10, 10};
  scene.object_sx = scene.object_sy = 0.5;
  scene.object_sz = 0.7;
  recomputeFaceGrasps(scene);
  for (std::size_t i = 0; i < boxes.size(); ++i)
    scene.obstacles.push_back({"box" + std::to_string(i), boxes[i], Json::object()});
  return scene;
}

TEST(CollisionWorld, BoxDistanceAndContact) {
  const Scene scene = roomWith({{5.0, 5.0, 1.0, 1.0, 0.0, 1.0}});
  const CollisionWorld world(scene);
  const Assembly box = objectAssembly(scene);
  // Box faces 0.25 from its centre, obstacle face at x = 4.5.
  EXPECT_NEAR(world.distance(box, {3.25, 5.0, 0.0}), 1.0, 1e-6);
  EXPECT_FALSE(world.collides(box, {3.25, 5.0, 0.0}));
  EXPECT_TRUE(world.collides(box, {4.3, 5.0, 0.0}));
  EXPECT_LE(world.distance(box, {4.3, 5.0, 0.0}), 0.0);
  // A rotated box reaches further: its corner is 0.25 * sqrt(2) from its centre.
  EXPECT_NEAR(world.distance(box, {3.25, 5.0, std::numbers::pi / 4}), 1.25 - 0.25 * std::sqrt(2.0),
              1e-6);
  EXPECT_EQ(world.obstaclesHit(box, {4.3, 5.0, 0.0}), std::vector<std::string>{"box0"});
}

TEST(CollisionWorld, BoundsAreWalls) {
  const Scene scene = roomWith({});
  const CollisionWorld world(scene);
  const Assembly box = objectAssembly(scene);
  EXPECT_FALSE(world.collides(box, {5.0, 5.0, 0.0}));
  EXPECT_NEAR(world.distance(box, {1.0, 5.0, 0.0}), 0.75, 1e-6);
  EXPECT_TRUE(world.collides(box, {0.2, 5.0, 0.0}));
  EXPECT_EQ(world.obstaclesHit(box, {9.9, 9.9, 0.0}),
            std::vector<std::string>{CollisionWorld::kBoundsName});
}

TEST(CollisionWorld, HoldingVolumeIsStretchedFootprint) {
  const Scene scene = roomWith({{5.0, 5.0, 1.0, 1.0, 0.0, 1.0}});
  const CollisionWorld world(scene);
  // Grasp 2 puts the robot on the -x side; its back is 0.25 + 0.15 + 0.36 = 0.76 behind the centre.
  const Assembly solid = transferAssembly(scene, 2);
  EXPECT_NEAR(solid.radius, std::hypot(0.76, 0.31), 1e-12);
  EXPECT_NEAR(world.distance(solid, {5.5 + 0.76 + 0.2, 5.0, 0.0}), 0.2, 1e-6);
  // The arms fill the gap: the holding volume touches the box face.
  const Assembly robot = holdingRobotAssembly(scene, 2);
  const Assembly walker = walkingAssembly(scene);
  const Pose2 robotPose = robotPoseForGrasp(scene, {7.0, 5.0, 0.0}, 2);
  const PrismPart standing = objectPrismAt(scene, {7.0, 5.0, 0.0});
  // Walking, the knees stand 0.08 ahead of the footprint, so 0.07 from the box.
  EXPECT_NEAR(world.distance(walker, robotPose, &standing), 0.07, 1e-6);
  EXPECT_LE(world.distance(robot, {7.0, 5.0, 0.0}, &standing), 1e-9);
  // The hands stand 0.10 beside the 0.5 m box's side faces, 0.12 along them from the grasped
  // face (x = 4.75 for the box at x = 5): wider than the robot's 0.62 m footprint.
  const CollisionWorld empty(roomWith({}));
  const PrismPart post{{4.81, 5.0 + 0.25 + 0.10 + 0.02, 0.0}, 0.02, 0.02, 1.0};
  EXPECT_NEAR(empty.distance(holdingRobotAssembly(scene, 2), {5.0, 5.0, 0.0}, &post), 0.01, 1e-6);
  const PrismPart behind{{4.81 - 0.13, 5.0 + 0.31 + 0.02, 0.0}, 0.02, 0.02, 1.0};
  EXPECT_NEAR(empty.distance(holdingRobotAssembly(scene, 2), {5.0, 5.0, 0.0}, &behind), 0.01, 1e-6);
}

TEST(CollisionWorld, StandingBoxIsAnObstacleForTheWalkingRobot) {
  const Scene scene = roomWith({});
  const CollisionWorld world(scene);
  const Assembly walker = walkingAssembly(scene);
  const PrismPart standing = objectPrismAt(scene, {5.0, 5.0, 0.0});
  EXPECT_FALSE(world.collides(walker, {5.0, 5.0, 0.0}));
  EXPECT_TRUE(world.collides(walker, {5.0, 5.0, 0.0}, &standing));
  EXPECT_FALSE(world.collides(walker, {6.0, 5.0, 0.0}, &standing));
}

TEST(CollisionWorld, MeshObstacle) {
  const Scene scene = loadScene(test::testData("corridor.json"));
  const CollisionWorld world(scene);
  const Assembly box = objectAssembly(scene);
  // The column (radius 0.2, 12 sides) stands at (5.2, 0.8).
  EXPECT_TRUE(world.collides(box, {5.2, 1.2, 0.0}));
  EXPECT_EQ(world.obstaclesHit(box, {5.2, 1.2, 0.0}), std::vector<std::string>{"column"});
  const double d = world.distance(box, {4.2, 0.8, 0.0});
  EXPECT_GT(d, 1.0 - 0.25 - 0.2 - 1e-6);
  EXPECT_LT(d, 1.0 - 0.25 - 0.2 * std::cos(std::numbers::pi / 12) + 1e-6);
}

TEST(CollisionWorld, CountsQueries) {
  const Scene scene = roomWith({{5.0, 5.0, 1.0, 1.0, 0.0, 1.0}});
  CollisionWorld world(scene);
  const Assembly box = objectAssembly(scene);
  world.collides(box, {1, 1, 0});
  world.collides(box, {2, 1, 0});
  world.distance(box, {1, 1, 0});
  EXPECT_EQ(world.counters().collision, 2u);
  EXPECT_EQ(world.counters().distance, 1u);
  world.resetCounters();
  EXPECT_EQ(world.counters().collision, 0u);
}

}  // namespace
}  // namespace pivot
