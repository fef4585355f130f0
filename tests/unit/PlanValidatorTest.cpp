// pivot validate's core: a hand-made valid plan passes; each kind of broken plan is rejected
// with the right reason.
#include <gtest/gtest.h>

#include <cmath>

#include "HandMadePlans.h"
#include "TestFiles.h"
#include "collision/CollisionWorld.h"
#include "plan/PlanJson.h"
#include "plan/PlanValidator.h"
#include "scene/SceneJson.h"

namespace pivot {
namespace {

using test::handMadePlan;
using test::straightTransfer;
using test::walk;

class PlanValidatorTest : public ::testing::Test {
 protected:
  PlanValidatorTest()
      : scene(loadScene(test::testData("corridor.json"))),
        world(scene),
        plan(handMadePlan(scene)) {}

  std::string violation(const Plan& p) {
    const PlanReport r = validatePlan(scene, world, p);
    return r.valid() ? "" : r.violation->describe();
  }

  void expectRejected(const Plan& p, const std::string& expected) {
    const std::string v = violation(p);
    EXPECT_NE(v.find(expected), std::string::npos)
        << "violation: '" << v << "'\nexpected:  '" << expected << "'";
  }

  Scene scene;
  CollisionWorld world;
  Plan plan;
};

TEST_F(PlanValidatorTest, HandMadePlanIsValid) {
  const PlanReport r = validatePlan(scene, world, plan);
  ASSERT_TRUE(r.valid()) << r.violation->describe();
  EXPECT_EQ(r.transfers, 2);
  EXPECT_EQ(r.transits, 1);
  EXPECT_NEAR(r.object_path_m, 2.0, 1e-9);
  EXPECT_GT(r.walk_m, 4.0);
}

TEST_F(PlanValidatorTest, SurvivesTheFileRoundTrip) {
  test::TempDir dir;
  savePlan(plan, dir.path() / "p.json");
  const Plan again = loadPlan(dir.path() / "p.json");
  EXPECT_EQ(planToText(again), planToText(plan));
  EXPECT_EQ(violation(again), "");
}

TEST_F(PlanValidatorTest, RejectsAPlanThatIsNotSolved) {
  plan.status = PlanStatus::Failed;
  plan.message = "no path";
  expectRejected(plan, "the plan's status is 'failed' (no path): not a solution");
}

TEST_F(PlanValidatorTest, RejectsWrongStart) {
  for (PlanSample& s : plan.segments[0].samples) {
    s.object.y += 0.1;
    s.robot = robotPoseForGrasp(scene, s.object, 2);
    s.edge = edgePoseForGrasp(scene, s.object, 2);
  }
  expectRejected(plan,
                 "segment 0, sample 0: the box's first pose is [2, 2.1, 0], expected [2, 2, 0]");
}

TEST_F(PlanValidatorTest, RejectsWrongGoal) {
  plan.segments[2].samples.resize(plan.segments[2].samples.size() - 10);
  expectRejected(plan, "segment 2, sample 90: the box's last pose");
}

TEST_F(PlanValidatorTest, RejectsGapsBetweenSamples) {
  auto& s = plan.segments[0].samples;
  s.erase(s.begin() + 50, s.begin() + 53);
  expectRejected(plan, "segment 0, sample 50: the box moves 0.04 m from the previous sample");
}

TEST_F(PlanValidatorTest, RejectsARobotThatLetsGoDuringATransfer) {
  plan.segments[0].samples[40].robot.x -= 0.05;
  expectRejected(plan, "segment 0, sample 40: the robot is [");
}

TEST_F(PlanValidatorTest, RejectsAGraspTheSceneDoesNotHave) {
  plan.segments[0].grasp = 7;
  expectRejected(plan, "segment 0: grasp 7 is not a grasp of the scene (it has 4)");
}

TEST_F(PlanValidatorTest, RejectsGraspsThatDoNotChain) {
  plan.segments[1].from_grasp = 1;
  expectRejected(
      plan, "segment 1, sample 0: starts with grasp 1 but the previous segment ends with grasp 2");
}

TEST_F(PlanValidatorTest, RejectsDiscontinuousSegments) {
  for (PlanSample& s : plan.segments[2].samples) {
    s.object.x += 0.05;
    s.robot = robotPoseForGrasp(scene, s.object, 0);
    s.edge = edgePoseForGrasp(scene, s.object, 0);
  }
  expectRejected(plan, "segment 2, sample 0: the box is [3.05, 2, 0], expected [3, 2, 0]");
}

TEST_F(PlanValidatorTest, RejectsSidewaysSlipOfTheEdge) {
  // The box slides diagonally while keeping its heading: the edge frame moves sideways.
  plan.segments[0] = straightTransfer(scene, 2, scene.start, {3.0, 2.0, 0.0});
  for (std::size_t k = 0; k < plan.segments[0].samples.size(); ++k) {
    PlanSample& s = plan.segments[0].samples[k];
    s.object.y += 0.001 * std::min<double>(static_cast<double>(k), 100.0 - static_cast<double>(k));
    s.robot = robotPoseForGrasp(scene, s.object, 2);
    s.edge = edgePoseForGrasp(scene, s.object, 2);
  }
  expectRejected(plan, "segment 0, sample 1: the edge frame slips sideways by 0.001 m");
}

TEST_F(PlanValidatorTest, RejectsTurningTighterThanTheRadius) {
  // Turn the box about its edge point: the edge frame spins on the spot.
  PlanSegment& seg = plan.segments[0];
  const Pose2 edge0 = *seg.samples[0].edge;
  for (int k = 1; k < 20; ++k) {
    const Pose2 edge{edge0.x, edge0.y, 0.01 * k};
    const Pose2 object = objectPoseFromEdge(scene, edge, 2);
    seg.samples.insert(seg.samples.begin() + k,
                       {object, robotPoseForGrasp(scene, object, 2), edge});
  }
  expectRejected(plan,
                 "segment 0, sample 1: the edge frame turns tighter than the turning radius 0.5 m");
}

TEST_F(PlanValidatorTest, RejectsABoxThatMovesDuringATransit) {
  plan.segments[1].samples[30].object.x += 0.001;
  expectRejected(plan, "segment 1, sample 30: the box moves during a transit");
}

TEST_F(PlanValidatorTest, RejectsWalkingThroughTheBox) {
  const Pose2 mid{3.0, 2.0, 0.0};
  const double pi = std::numbers::pi;
  plan.segments[1] =
      walk(mid, 2, 0,
           {robotPoseForGrasp(scene, mid, 2), {2.42, 2.0, pi}, robotPoseForGrasp(scene, mid, 0)});
  expectRejected(plan, "the walking robot at [");
}

TEST_F(PlanValidatorTest, RejectsCollisionsWithObstacles) {
  scene.obstacles.push_back({"post", BoxObstacle{4.6, 2.0, 0.01, 0.3, 0.0, 1.0}, Json::object()});
  const CollisionWorld blocked(scene);
  const PlanReport r = validatePlan(scene, blocked, plan);
  ASSERT_FALSE(r.valid());
  EXPECT_EQ(r.violation->segment, 2);
  EXPECT_NE(r.violation->what.find("the robot holding the box"), std::string::npos)
      << r.violation->what;
}

TEST_F(PlanValidatorTest, RejectsLeavingTheBounds) {
  scene.bounds.ymax = 3.1;
  const CollisionWorld small(scene);
  const PlanReport r = validatePlan(scene, small, plan);
  ASSERT_FALSE(r.valid());
  EXPECT_EQ(r.violation->segment, 1);
  EXPECT_NE(r.violation->what.find("'bounds'"), std::string::npos)
      << r.violation->what;
}

TEST_F(PlanValidatorTest, RejectsATighterTurningRadiusThanTheScene) {
  plan.turning_radius = 0.3;
  expectRejected(plan, "the plan was made with turning radius 0.3 m, the scene asks for 0.5 m");
}

TEST_F(PlanValidatorTest, ParsingRejectsAWrongRegraspCount) {
  Json doc = planToJson(plan);
  doc["regrasps"] = 2;
  try {
    parsePlan(doc, "p.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "p.json: regrasps: says 2 but the plan has 1 transit segments");
  }
  doc["format"] = "pivot-plan/9";
  EXPECT_THROW(parsePlan(doc, "p.json"), InputError);
}

}  // namespace
}  // namespace pivot
