// The optimizer's regrasp removal: a plan with a regrasp it does not need, made by hand in the
// open room, loses the regrasp, stays valid and needs less robot motion.
#include <gtest/gtest.h>

#include "TestFiles.h"
#include "collision/Assembly.h"
#include "optimize/PlanOptimizer.h"
#include "optimize/PlanningRun.h"
#include "plan/MotionTime.h"
#include "plan/PlanValidator.h"
#include "regrasp/PlanExtraction.h"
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

}  // namespace
}  // namespace pivot
