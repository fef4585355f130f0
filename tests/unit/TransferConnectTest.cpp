#include "regrasp/TransferConnect.h"

#include <gtest/gtest.h>

#include "TestFiles.h"
#include "collision/CollisionWorld.h"
#include "scene/SceneJson.h"

namespace pivot {
namespace {

struct Room {
  explicit Room(const char* name)
      : scene(loadScene(test::sourceFile(std::string("scenes/") + name + ".json"))),
        world(scene),
        validator(world, 0.01),
        steering(scene.planner.turning_radius) {}
  Scene scene;
  CollisionWorld world;
  MotionValidator validator;
  ReedsSheppSteering steering;
};

// Each link of the chain is free for robot + arms + box along the curve it was steered on.
void expectFreeChain(const Room& s, int grasp, const TransferConnect::Chain& chain) {
  ASSERT_EQ(chain.forward.size() + 1, chain.boxes.size());
  const Assembly held = transferAssemblyInEdgeFrame(s.scene, grasp);
  for (std::size_t i = 0; i + 1 < chain.boxes.size(); ++i) {
    const Pose2 a = edgePoseForGrasp(s.scene, chain.boxes[i], grasp);
    const Pose2 b = edgePoseForGrasp(s.scene, chain.boxes[i + 1], grasp);
    const PlanarPath path = chain.forward[i] ? s.steering.path(a, b) : s.steering.path(b, a);
    EXPECT_TRUE(s.validator.validate(held, path)) << "link " << i;
  }
}

TEST(TransferConnect, TurnsTheHeldBoxRoundInOpenSpace) {
  // The robot holding face 0 goes from west of the box to east of it without letting go: the
  // two poses are a U-turn apart.
  const Room s("open_room");
  const TransferConnect connect(s.scene, s.validator, s.steering, 0);
  const Pose2 from{1.5, 1.2, 0.0}, to{6.5, 3.8, 3.14159};
  Rng rng(7);
  const auto chain = connect.connect(from, to, rng, 300, 2.0);
  ASSERT_TRUE(chain.has_value());
  EXPECT_EQ(chain->boxes.front(), from);
  EXPECT_EQ(chain->boxes.back(), to);
  expectFreeChain(s, 0, *chain);
}

TEST(TransferConnect, GoesRoundAPillarInTheWay) {
  // The direct move runs into pillar_a: the trees find a way round it.
  const Room s("open_room");
  const int grasp = 0;
  const Pose2 from{1.5, 2.5, 0.0}, to{4.6, 2.5, 0.0};
  const Assembly held = transferAssemblyInEdgeFrame(s.scene, grasp);
  ASSERT_FALSE(s.validator.validate(held, s.steering.path(edgePoseForGrasp(s.scene, from, grasp),
                                                          edgePoseForGrasp(s.scene, to, grasp))));
  const TransferConnect connect(s.scene, s.validator, s.steering, grasp);
  Rng rng(7);
  const auto chain = connect.connect(from, to, rng, 300, 2.0);
  ASSERT_TRUE(chain.has_value());
  EXPECT_GT(chain->boxes.size(), 2u);
  expectFreeChain(s, grasp, *chain);
}

TEST(TransferConnect, DoesNotCarryTheBoxThroughASlotOnlyTheBoxFits) {
  // one_passage's slot lets the box through, not the robot holding it: no chain.
  const Room s("one_passage");
  const TransferConnect connect(s.scene, s.validator, s.steering, 0);
  Rng rng(7);
  EXPECT_FALSE(connect.connect(s.scene.start, s.scene.goal, rng, 300, 2.0).has_value());
}

TEST(TransferConnect, SameSeedGivesTheSameChain) {
  const Room s("open_room");
  const TransferConnect connect(s.scene, s.validator, s.steering, 2);
  const Pose2 from{1.5, 1.2, 0.0}, to{6.5, 3.8, 1.0};
  Rng a(3), b(3);
  const auto ca = connect.connect(from, to, a, 300, 2.0);
  const auto cb = connect.connect(from, to, b, 300, 2.0);
  ASSERT_TRUE(ca && cb);
  EXPECT_EQ(ca->boxes, cb->boxes);
  EXPECT_EQ(ca->forward, cb->forward);
}

}  // namespace
}  // namespace pivot
