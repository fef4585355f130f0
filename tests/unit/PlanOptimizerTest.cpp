// The optimizer's regrasp changes, on plans made by hand: a regrasp the plan does not need is
// removed; a regrasp between two posts, where the robot cannot walk round the box, is moved to
// where it can; each keeps the plan valid and needs less robot motion.
#include <gtest/gtest.h>

#include "TestFiles.h"
#include "collision/Assembly.h"
#include "optimize/PlanOptimizer.h"
#include "pipeline/PlanningRun.h"
#include "plan/MotionTime.h"
#include "plan/PlanValidator.h"
#include "regrasp/PlanExtraction.h"
#include "regrasp/WalkRoadmap.h"
#include "scene/SceneJson.h"
#include "steering/ReedsShepp.h"
#include "steering/WalkingSteering.h"

namespace pivot {
namespace {

// open_room's plan with its one transfer cut in the middle by a walk to another grasp, the
// box then carried to the goal with that grasp.
Plan planWithNeedlessRegrasp(const Scene& scene, const CollisionWorld& world) {
  RegraspSettings settings;
  RegraspPlanner planner(scene, settings);
  Plan plan = runPlanning(planner, scene, settings).plan;
  EXPECT_EQ(plan.regrasps(), 0);
  const PlanSegment whole = plan.segments.at(0);
  const int g = whole.grasp;
  const MotionValidator validator(world, settings.clearance);
  const WalkingSteering walking;
  const ReedsSheppSteering rs(scene.planner.turning_radius);
  const Assembly walker = walkingAssembly(scene);
  for (std::size_t j = whole.samples.size() / 2; j + 1 < whole.samples.size(); j += 20) {
    const Pose2 box = whole.samples[j].object;
    const PrismPart standing = objectPrismAt(scene, box);
    for (int h = 0; h < static_cast<int>(scene.grasps.size()); ++h) {
      if (h == g) continue;
      // Step back from the box, across to in front of the other grasp, and in.
      const Pose2 from = robotPoseForGrasp(scene, box, g), to = robotPoseForGrasp(scene, box, h);
      PlanarPath walk(from, walking.settings().turning_radius);
      walk.appendPath(walking.linearPath(from, compose(from, {-0.8, 0.0, 0.0})));
      walk.appendPath(
          walking.linearPath(compose(from, {-0.8, 0.0, 0.0}), compose(to, {-0.8, 0.0, 0.0})));
      walk.appendPath(walking.linearPath(compose(to, {-0.8, 0.0, 0.0}), to));
      const PlanarPath carry =
          rs.path(edgePoseForGrasp(scene, box, h), edgePoseForGrasp(scene, scene.goal, h));
      if (!validator.validate(walker, walk, &standing) ||
          !validator.validate(transferAssemblyInEdgeFrame(scene, h), carry))
        continue;
      PlanSegment first = whole;
      first.samples.resize(j + 1);
      PlanSegment second = sampleTransfer(scene, h, carry);
      second.samples.front() = {box, to, edgePoseForGrasp(scene, box, h)};
      second.samples.back().object = scene.goal;
      plan.segments = {first, sampleTransit(box, g, h, walk), second};
      plan.segments[1].samples.front().robot = from;
      plan.segments[1].samples.back().robot = to;
      if (validatePlan(scene, world, plan).valid()) return plan;
    }
  }
  ADD_FAILURE() << "no regrasp could be put in open_room's plan";
  return plan;
}

TEST(PlanOptimizer, RemovesARegraspWhereTheGraspHeldBeforeCanCarryOn) {
  const Scene scene = loadScene(test::sourceFile("scenes/open_room.json"));
  const CollisionWorld world(scene);
  const Plan input = planWithNeedlessRegrasp(scene, world);
  ASSERT_EQ(input.regrasps(), 1);
  ASSERT_TRUE(validatePlan(scene, world, input).valid());
  const MotionTimeModel model;

  Plan optimized = input;
  Rng rng(3);
  Trace trace;
  const OptimizeReport report = optimizePlan(scene, world, optimized, rng, &trace);
  EXPECT_EQ(report.dropped_regrasps, 1);
  EXPECT_EQ(optimized.regrasps(), 0);
  EXPECT_TRUE(validatePlan(scene, world, optimized).valid());
  EXPECT_LT(planMotionSeconds(optimized, model), planMotionSeconds(input, model) - 20.0);
  bool noted = false;
  for (const TraceEvent& e : trace.events())
    noted =
        noted || (e.type == TraceEvent::Type::Optimize && e.text.rfind("removed regrasp", 0) == 0);
  EXPECT_TRUE(noted);

  // Switched off (the drop-regrasps addition), the regrasp stays.
  Plan kept = input;
  OptimizeSettings off;
  off.drop_regrasps = false;
  Rng rng2(3);
  EXPECT_EQ(optimizePlan(scene, world, kept, rng2, nullptr, off).dropped_regrasps, 0);
  EXPECT_EQ(kept.regrasps(), 1);
}

// A 9 x 6 m room with two posts 1.9 m apart across the middle of the box's straight way.
Scene sceneBetweenPosts() {
  const Json doc = Json::parse(R"({
    "format": "pivot-scene/1", "name": "between_posts", "bounds": [0, 0, 9, 6],
    "object": {"size": [0.5, 0.5, 0.7]},
    "robot": {"model": "assets/hrp2/hrp2.urdf", "footprint": [0.36, 0.62], "height": 1.54,
              "grasp_gap": 0.15},
    "grasps": "faces", "start": [1.5, 3.0, 0.0], "goal": [7.5, 3.0, 0.0],
    "obstacles": [
      {"name": "post_s", "box": {"center": [4.5, 2.05], "size": [0.3, 0.3], "height": 1.2}},
      {"name": "post_n", "box": {"center": [4.5, 3.95], "size": [0.3, 0.3], "height": 1.2}}],
    "planner": {"turning_radius": 0.5}})");
  return parseScene(doc, test::sourceFile("scenes/between_posts.json"));
}

// The box pushed east to between the posts, a walk to its other side through the walking
// roadmap (the posts leave no room to walk round it there), the box pulled on to the goal.
Plan planWithRegraspBetweenPosts(const Scene& scene, const CollisionWorld& world) {
  const Pose2 between{4.5, 3.0, 0.0};
  int behind = -1, ahead = -1;
  for (int g = 0; g < static_cast<int>(scene.grasps.size()); ++g) {
    const Pose2 robot = robotPoseForGrasp(scene, between, g);
    if (robot.x < between.x - 0.3) behind = g;
    if (robot.x > between.x + 0.3) ahead = g;
  }
  EXPECT_GE(behind, 0);
  EXPECT_GE(ahead, 0);
  const RegraspSettings settings;
  const MotionValidator validator(world, settings.clearance);
  const ReedsSheppSteering rs(scene.planner.turning_radius);
  const WalkingSteering walking(
      {scene.planner.walk_turning_radius, scene.planner.walk_linear_max, 0.3});
  WalkRoadmap walks(scene, world, validator, walking);
  Rng rng(5);
  walks.build(rng, nullptr);
  const std::optional<PlanarPath> walk =
      walks.query(robotPoseForGrasp(scene, between, behind),
                  robotPoseForGrasp(scene, between, ahead), objectPrismAt(scene, between));
  EXPECT_TRUE(walk.has_value());
  Plan plan;
  plan.scene = scene.name;
  plan.status = PlanStatus::Solved;
  if (!walk) return plan;
  PlanSegment push = sampleTransfer(scene, behind,
                                    rs.path(edgePoseForGrasp(scene, scene.start, behind),
                                            edgePoseForGrasp(scene, between, behind)));
  PlanSegment pull = sampleTransfer(
      scene, ahead,
      rs.path(edgePoseForGrasp(scene, between, ahead), edgePoseForGrasp(scene, scene.goal, ahead)));
  PlanSegment transit = sampleTransit(between, behind, ahead, *walk);
  transit.samples.front().robot = push.samples.back().robot;
  transit.samples.back().robot = pull.samples.front().robot;
  plan.segments = {push, transit, pull};
  return plan;
}

TEST(PlanOptimizer, MovesARegraspToWhereTheRobotCanWalkRoundTheBox) {
  const Scene scene = sceneBetweenPosts();
  const CollisionWorld world(scene);
  const Plan input = planWithRegraspBetweenPosts(scene, world);
  ASSERT_EQ(input.regrasps(), 1);
  const PlanReport check = validatePlan(scene, world, input);
  ASSERT_TRUE(check.valid()) << check.violation->describe();
  const MotionTimeModel model;

  OptimizeSettings moveOnly;
  moveOnly.drop_regrasps = false;
  moveOnly.replan_transfers = false;
  Plan optimized = input;
  Rng rng(3);
  Trace trace;
  const OptimizeReport report = optimizePlan(scene, world, optimized, rng, &trace, moveOnly);
  EXPECT_EQ(report.moved_regrasps, 1);
  ASSERT_EQ(optimized.regrasps(), 1);
  EXPECT_TRUE(validatePlan(scene, world, optimized).valid());
  // The regrasp now happens clear of the posts, at least 0.5 m before or after them.
  const Pose2 standing = optimized.segments.at(1).samples.front().object;
  EXPECT_GE(std::abs(standing.x - 4.5), 0.5);
  EXPECT_LT(planMotionSeconds(optimized, model), planMotionSeconds(input, model) - 5.0);
  bool noted = false;
  for (const TraceEvent& e : trace.events())
    noted =
        noted || (e.type == TraceEvent::Type::Optimize && e.text.rfind("moved regrasp", 0) == 0);
  EXPECT_TRUE(noted);

  // Switched off (the move-regrasps addition), the regrasp stays between the posts.
  OptimizeSettings off = moveOnly;
  off.move_regrasps = false;
  Plan kept = input;
  Rng rng2(3);
  EXPECT_EQ(optimizePlan(scene, world, kept, rng2, nullptr, off).moved_regrasps, 0);
  EXPECT_NEAR(kept.segments.at(1).samples.front().object.x, 4.5, 1e-9);
}

// open_room's plan with its transfer sent round by a far corner of the room.
Plan planWithDetour(const Scene& scene, const CollisionWorld& world) {
  RegraspSettings settings;
  RegraspPlanner planner(scene, settings);
  Plan plan = runPlanning(planner, scene, settings).plan;
  EXPECT_EQ(plan.regrasps(), 0);
  const int g = plan.segments.at(0).grasp;
  const MotionValidator validator(world, settings.clearance);
  const ReedsSheppSteering rs(scene.planner.turning_radius);
  const Assembly held = transferAssemblyInEdgeFrame(scene, g);
  for (const Pose2 far : {Pose2{7.0, 1.0, 0.0}, Pose2{1.5, 4.0, 1.5708}, Pose2{4.0, 4.2, 0.0}}) {
    const Pose2 start = edgePoseForGrasp(scene, scene.start, g);
    const Pose2 corner = edgePoseForGrasp(scene, far, g);
    const Pose2 goal = edgePoseForGrasp(scene, scene.goal, g);
    PlanarPath detour = rs.path(start, corner);
    const PlanarPath back = rs.path(corner, goal);
    if (!validator.validate(held, detour) || !validator.validate(held, back)) continue;
    detour.appendPath(back);
    PlanSegment carry = sampleTransfer(scene, g, detour);
    carry.samples.front() = plan.segments[0].samples.front();
    carry.samples.back() = plan.segments[0].samples.back();
    plan.segments = {carry};
    if (validatePlan(scene, world, plan).valid()) return plan;
  }
  ADD_FAILURE() << "no detour could be put in open_room's plan";
  return plan;
}

TEST(PlanOptimizer, PlansATransferAgainWhereAShorterOneExists) {
  const Scene scene = loadScene(test::sourceFile("scenes/open_room.json"));
  const CollisionWorld world(scene);
  const Plan input = planWithDetour(scene, world);
  ASSERT_TRUE(validatePlan(scene, world, input).valid());
  const MotionTimeModel model;

  // Only the whole transfer is tried as one shortcut, so what else shortens it is the re-plan.
  OptimizeSettings replanOnly;
  replanOnly.shortcut_attempts = 0;
  Plan optimized = input;
  Rng rng(3);
  Trace trace;
  const OptimizeReport report = optimizePlan(scene, world, optimized, rng, &trace, replanOnly);
  EXPECT_EQ(report.replanned_transfers, 1);
  EXPECT_TRUE(validatePlan(scene, world, optimized).valid());
  EXPECT_LT(planLength(optimized), planLength(input) - 1.0);
  EXPECT_LT(planMotionSeconds(optimized, model), planMotionSeconds(input, model) - 20.0);
  bool noted = false;
  for (const TraceEvent& e : trace.events())
    noted =
        noted || (e.type == TraceEvent::Type::Optimize && e.text.rfind("planned transfer", 0) == 0);
  EXPECT_TRUE(noted);

  // Switched off (the replan-transfers addition), the detour stays.
  OptimizeSettings off = replanOnly;
  off.replan_transfers = false;
  Plan kept = input;
  Rng rng2(3);
  EXPECT_EQ(optimizePlan(scene, world, kept, rng2, nullptr, off).replanned_transfers, 0);
  EXPECT_NEAR(planLength(kept), planLength(input), 1e-9);
}

}  // namespace
}  // namespace pivot
