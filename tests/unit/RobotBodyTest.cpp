#include "robot/RobotBody.h"

#include <gtest/gtest.h>

#include "TestFiles.h"
#include "collision/CollisionWorld.h"
#include "robot/Kinematics.h"
#include "robot/Standing.h"

namespace pivot {
namespace {

Solid box(double x, double y, double z, double sx, double sy, double sz) {
  Solid s;
  s.size = {sx, sy, sz};
  s.pose.translation() << x, y, z;
  return s;
}

TEST(Solid, TouchingAndSeparateShapes) {
  EXPECT_TRUE(solidsTouch(box(0, 0, 0, 1, 1, 1), box(0.9, 0, 0, 1, 1, 1)));
  EXPECT_FALSE(solidsTouch(box(0, 0, 0, 1, 1, 1), box(1.1, 0, 0, 1, 1, 1)));
  // A box turned 45 degrees reaches sqrt(2)/2 along x.
  Solid turned = box(1.15, 0, 0, 1, 1, 1);
  turned.pose.linear() = Eigen::AngleAxisd(0.785398, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(solidsTouch(box(0, 0, 0, 1, 1, 1), turned));
  Solid sphere;
  sphere.shape = Solid::Shape::Sphere;
  sphere.size = {0.2, 0, 0};
  sphere.pose.translation() << 0.65, 0, 0;
  EXPECT_TRUE(solidsTouch(box(0, 0, 0, 1, 1, 1), sphere));
  sphere.pose.translation() << 0.75, 0, 0;
  EXPECT_FALSE(solidsTouch(box(0, 0, 0, 1, 1, 1), sphere));
  Solid cylinder;  // along z: radius 0.1, 1 m long
  cylinder.shape = Solid::Shape::Cylinder;
  cylinder.size = {0.1, 1.0, 0};
  cylinder.pose.translation() << 0, 0, 0.95;
  EXPECT_TRUE(solidsTouch(box(0, 0, 0, 1, 1, 1), cylinder));
  cylinder.pose.translation() << 0, 0, 1.05;
  EXPECT_FALSE(solidsTouch(box(0, 0, 0, 1, 1, 1), cylinder));
}

Scene roomWithPost() {
  Scene scene;
  scene.bounds = {0.0, 0.0, 4.0, 4.0};
  Obstacle post;
  post.name = "post";
  post.shape = BoxObstacle{2.0, 2.0, 0.2, 0.2, 0.0, 0.5};  // 0.5 m tall
  scene.obstacles.push_back(post);
  return scene;
}

TEST(CollisionWorld, SolidTouchingNamesTheObstacleIn3D) {
  const CollisionWorld world(roomWithPost());
  EXPECT_EQ(world.obstacleTouching(box(2.0, 2.0, 0.3, 0.1, 0.1, 0.1)), "post");
  // Above the post's top, and beside it: clear.
  EXPECT_EQ(world.obstacleTouching(box(2.0, 2.0, 0.6, 0.1, 0.1, 0.1)), "");
  EXPECT_EQ(world.obstacleTouching(box(2.3, 2.0, 0.3, 0.1, 0.1, 0.1)), "");
  EXPECT_EQ(world.obstacleTouching(box(-0.1, 2.0, 0.3, 0.1, 0.1, 0.1)),
            CollisionWorld::kBoundsName);
}

struct Hrp2Body {
  RobotModel model = RobotModel::load(test::sourceFile("assets/hrp2/hrp2.urdf"));
  Eigen::VectorXd q = standingPose(model);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> poses;
  Hrp2Body() { base.translation() << 1.0, 2.0, model.profile()->waist_height; }
  const std::vector<Eigen::Isometry3d>& at() {
    forwardKinematics(model, base, q, poses);
    return poses;
  }
  int joint(const char* name) const {
    return model.joints()[static_cast<std::size_t>(model.jointIndex(name))].qIndex;
  }
};

TEST(RobotBody, FindsTheLinkThatTouchesAnObstacle) {
  Hrp2Body h;
  const CollisionWorld world(roomWithPost());
  const RobotBody body(h.model, h.at());
  EXPECT_EQ(body.skippedMeshes(), 0);
  EXPECT_GT(body.shapeCount(), 20u);
  EXPECT_FALSE(body.obstacleContact(world, h.at()));
  // Standing just beside the post, the right foot is on it (the post is only 0.5 m tall).
  h.base.translation() << 2.0, 2.2, h.model.profile()->waist_height;
  const auto c = body.obstacleContact(world, h.at());
  ASSERT_TRUE(c);
  EXPECT_EQ(c->link.rfind("RLEG_", 0), 0u) << c->link;
  EXPECT_EQ(c->other, "post");
}

TEST(RobotBody, FindsAnArmInTheChestButNotLinksThatTouchByDesign) {
  Hrp2Body h;
  const RobotBody body(h.model, h.at());
  EXPECT_GT(body.selfPairCount(), 100u);
  // Half-sitting, and walking postures near it, touch nothing.
  EXPECT_FALSE(body.selfContact(h.at()));
  h.q[h.joint("RLEG_JOINT2")] -= 0.3;
  h.q[h.joint("RLEG_JOINT3")] += 0.4;
  EXPECT_FALSE(body.selfContact(h.at()));
  // The left arm swung across the chest.
  h.q[h.joint("LARM_JOINT0")] = -1.2;
  h.q[h.joint("LARM_JOINT1")] = -0.6;
  h.q[h.joint("LARM_JOINT3")] = -1.6;
  const auto c = body.selfContact(h.at());
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->link.find("LARM_") != std::string::npos ||
              c->other.find("LARM_") != std::string::npos)
      << c->link << " " << c->other;
}

TEST(RobotBody, IgnoresTheHandsOnTheBox) {
  Hrp2Body h;
  const RobotBody body(h.model, h.at());
  const int wrist = h.model.linkIndex("RARM_LINK5");
  const std::vector<bool> hand = body.subtree(wrist);
  EXPECT_TRUE(hand[static_cast<std::size_t>(wrist)]);
  EXPECT_TRUE(hand[static_cast<std::size_t>(h.model.linkIndex("RARM_LINK6"))]);
  EXPECT_TRUE(hand[static_cast<std::size_t>(h.model.linkIndex("right_hand"))]);
  EXPECT_FALSE(hand[static_cast<std::size_t>(h.model.linkIndex("RARM_LINK4"))]);
  EXPECT_FALSE(hand[static_cast<std::size_t>(h.model.linkIndex("LARM_LINK5"))]);
  // A small block at the right palm touches the hand only.
  const std::vector<Eigen::Isometry3d>& poses = h.at();
  const Eigen::Vector3d palm =
      poses[static_cast<std::size_t>(h.model.linkIndex("right_hand"))].translation();
  const Solid block = box(palm.x(), palm.y() + 0.02, palm.z(), 0.04, 0.04, 0.04);
  const std::vector<bool> none(h.model.links().size(), false);
  const auto c = body.solidContact(block, "the block", poses, none);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->other, "the block");
  EXPECT_TRUE(hand[static_cast<std::size_t>(h.model.linkIndex(c->link))]) << c->link;
  EXPECT_FALSE(body.solidContact(block, "the block", poses, hand));
}

}  // namespace
}  // namespace pivot
