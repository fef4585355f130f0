// The whole planner on the reference scenes: solved plans are valid, regrasps happen where the
// scene needs them, runs are reproducible, and the trace rebuilds the planner's roadmaps.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <random>

#include "TestFiles.h"
#include "collision/MotionValidator.h"
#include "pipeline/PlanningRun.h"
#include "plan/PlanJson.h"
#include "plan/PlanValidator.h"
#include "regrasp/MultiplexedRoadmaps.h"
#include "regrasp/VisibilityPrm.h"
#include "regrasp/WalkRoadmap.h"
#include "scene/SceneJson.h"
#include "steering/ReedsShepp.h"
#include "steering/WalkingSteering.h"
#include "trace/TraceJson.h"
#include "trace/TraceReplay.h"

namespace pivot {
namespace {

struct Outcome {
  Plan plan;
  std::string trace;
  PlanReport report;
};

Outcome plan(const std::string& name, std::uint64_t seed,
             PlannerMethod method = PlannerMethod::Full) {
  const Scene scene = loadScene(test::sourceFile("scenes/" + name + ".json"));
  RegraspSettings settings;
  settings.seed = seed;
  settings.method = method;
  settings.time_limit_s = scene.planner.time_limit_s;
  RegraspPlanner planner(scene, settings);
  PlanningRun run = runPlanning(planner, scene, settings);
  Outcome out;
  out.report = validatePlan(scene, planner.world(), run.plan);
  out.plan = std::move(run.plan);
  out.plan.planning_time_s = 0.0;
  out.plan.stats.erase("phase_time_s");
  out.trace = traceToText(planner.trace(), {scene.name, seed, static_cast<int>(scene.grasps.size()),
                                            scene.planner.turning_radius});
  return out;
}

struct SceneCase {
  const char* scene;
  int min_regrasps;
  int max_regrasps;
  const char* boxes = nullptr;  ///< for a mesh twin: the scene with the same walls as boxes
};

void PrintTo(const SceneCase& c, std::ostream* os) {
  *os << c.scene;
}

class ReferenceScenes : public ::testing::TestWithParam<std::tuple<SceneCase, int>> {};

TEST_P(ReferenceScenes, SolvedPlansAreValidAndRegraspWhereNeeded) {
  const auto [c, seed] = GetParam();
  const Outcome out = plan(c.scene, static_cast<std::uint64_t>(seed));
  ASSERT_EQ(out.plan.status, PlanStatus::Solved) << out.plan.message;
  EXPECT_TRUE(out.report.valid()) << out.report.violation->describe();
  EXPECT_GE(out.plan.regrasps(), c.min_regrasps);
  EXPECT_LE(out.plan.regrasps(), c.max_regrasps);
  if (c.boxes == nullptr) return;
  // The twin's plan is valid among the same walls written as boxes, too.
  const Scene boxes = loadScene(test::sourceFile("scenes/" + std::string(c.boxes) + ".json"));
  const PlanReport report = validatePlan(boxes, CollisionWorld(boxes), out.plan);
  EXPECT_TRUE(report.valid()) << report.violation->describe();
}

// The mesh twins (the same walls as one OBJ each, as one room OBJ with a floor slab, and as
// OBJs authored in a turned frame) plan like the box scenes. Seeds 1 to 3 take the regrasps
// the scenes need and no more: none in the open room, one per passage (docs/benchmarks.md has
// the figures over 50 seeds).
INSTANTIATE_TEST_SUITE_P(
    Seeds, ReferenceScenes,
    ::testing::Combine(::testing::Values(SceneCase{"open_room", 0, 0},
                                         SceneCase{"one_passage", 1, 1},
                                         SceneCase{"one_passage_walls", 1, 1, "one_passage"},
                                         SceneCase{"one_passage_room", 1, 1, "one_passage"},
                                         SceneCase{"one_passage_turned", 1, 1, "one_passage"},
                                         SceneCase{"two_passages", 2, 2},
                                         SceneCase{"two_passages_walls", 2, 2, "two_passages"},
                                         SceneCase{"two_passages_room", 2, 2, "two_passages"},
                                         SceneCase{"two_passages_turned", 2, 2, "two_passages"}),
                       ::testing::Values(1, 2, 3)),
    [](const auto& info) {
      return std::string(std::get<0>(info.param).scene) + "_seed" +
             std::to_string(std::get<1>(info.param));
    });

TEST(RegraspPlanner, WallsWrittenInATurnedFrameGiveTheSamePlanAsBoxes) {
  // One OBJ per wall, authored in centimetres in a frame turned from the wall, posed back: the
  // same footprints as the boxes to the micrometre, so the same plan.
  for (const char* name : {"one_passage", "two_passages"}) {
    const Outcome boxes = plan(name, 2);
    const Outcome meshes = plan(std::string(name) + "_turned", 2);
    ASSERT_EQ(boxes.plan.status, PlanStatus::Solved);
    EXPECT_EQ(planToText(boxes.plan).substr(planToText(boxes.plan).find("\"segments\"")),
              planToText(meshes.plan).substr(planToText(meshes.plan).find("\"segments\"")))
        << name;
  }
}

TEST(RegraspPlanner, SameSeedGivesIdenticalPlanAndTrace) {
  const Outcome a = plan("one_passage", 5);
  const Outcome b = plan("one_passage", 5);
  ASSERT_EQ(a.plan.status, PlanStatus::Solved);
  EXPECT_EQ(planToText(a.plan), planToText(b.plan));
  EXPECT_EQ(a.trace, b.trace);
  const Outcome c = plan("one_passage", 6);
  EXPECT_NE(a.trace, c.trace);
}

TEST(RegraspPlanner, UnreachableGoalIsProvedAtOnce) {
  const Outcome out = plan("unreachable", 1);
  EXPECT_EQ(out.plan.status, PlanStatus::Failed);
  EXPECT_EQ(out.plan.message.rfind("unreachable:", 0), 0u) << out.plan.message;
  EXPECT_TRUE(out.plan.segments.empty());
}

TEST(RegraspPlanner, VariantsRunAndDiffusionOnlySolvesTheOpenRoom) {
  const Outcome diffusion = plan("open_room", 1, PlannerMethod::DiffusionOnly);
  ASSERT_EQ(diffusion.plan.status, PlanStatus::Solved) << diffusion.plan.message;
  EXPECT_TRUE(diffusion.report.valid());
  EXPECT_EQ(diffusion.plan.stats["method"], "diffusion-only");
  // diffusion-only skips the visibility PRM: its object roadmap starts from start and goal.
  EXPECT_EQ(diffusion.trace.find("\"kind\":\"guard\""), std::string::npos);
  const Outcome prm = plan("open_room", 1, PlannerMethod::PrmOnly);
  EXPECT_EQ(prm.plan.stats["diffusion_nodes"], 0);
}

TEST(RegraspPlanner, TheRunClosesTheTraceOnceWhateverTheOutcome) {
  for (const char* name : {"open_room", "unreachable"}) {
    for (const bool optimize : {true, false}) {
      const Scene scene = loadScene(test::sourceFile(std::string("scenes/") + name + ".json"));
      RegraspSettings settings;
      settings.optimize = optimize;
      RegraspPlanner planner(scene, settings);
      const PlanningRun run = runPlanning(planner, scene, settings);
      const auto& events = planner.trace().events();
      const auto isDone = [](const TraceEvent& e) {
        return e.type == TraceEvent::Type::Phase && e.phase == Phase::Done;
      };
      EXPECT_EQ(std::count_if(events.begin(), events.end(), isDone), 1) << name;
      ASSERT_FALSE(events.empty());
      EXPECT_TRUE(isDone(events.back())) << name;
      EXPECT_EQ(run.plan.stats["trace_events"], events.size()) << name;
      EXPECT_EQ(run.plan.status == PlanStatus::Solved, std::string(name) == "open_room");
    }
  }
}

TEST(RegraspPlanner, TraceRebuildsTheRoadmaps) {
  const Scene scene = loadScene(test::sourceFile("scenes/one_passage.json"));
  RegraspSettings settings;
  settings.seed = 2;
  RegraspPlanner planner(scene, settings);
  runPlanning(planner, scene, settings);
  const auto& events = planner.trace().events();
  const RoadmapState state = replay(events, events.size(), static_cast<int>(scene.grasps.size()));
  EXPECT_EQ(state.phase, Phase::Done);
  EXPECT_TRUE(state.solved);
  EXPECT_EQ(state.object.nodeCount(), planner.objectRoadmap().roadmap().nodeCount());
  EXPECT_EQ(state.object.edgeCount(), planner.objectRoadmap().roadmap().edgeCount());
  EXPECT_EQ(state.walk.nodeCount(), planner.walkRoadmap().roadmap().nodeCount());
  EXPECT_EQ(state.regrasp.edgeCount(), planner.multiplexed().regraspRoadmap().edgeCount());
  for (int g = 0; g < 4; ++g) {
    EXPECT_EQ(state.grasps[g].nodeCount(), planner.multiplexed().graspRoadmap(g).nodeCount());
    EXPECT_EQ(state.grasps[g].edgeCount(), planner.multiplexed().graspRoadmap(g).edgeCount());
  }
  // The file says the same as the events in memory.
  const Json doc = parseJsonText(traceToText(planner.trace(), {scene.name, 2, 4, 0.5}), "t.json");
  EXPECT_EQ(parseTrace(doc, "t.json").events.size(), events.size());
}

// The gaps between walls that the box fits through get straight crossings whatever the seed:
// the slots of two_passages, where the regrasps happen.
TEST(RegraspPlanner, VisibilityPrmCrossesEverySlot) {
  const Scene scene = loadScene(test::sourceFile("scenes/two_passages.json"));
  const CollisionWorld world(scene);
  const MotionValidator validator(world);
  const ReedsSheppSteering steering(scene.planner.turning_radius);
  const RegraspSettings settings;
  VisibilityPrm prm(scene, world, validator, steering, settings, nullptr);
  Rng rng(99);
  for (int i = 0; i < 40; ++i) prm.step(rng);
  // Each way round: the box is the same either way, but the robot holds the other face.
  for (const Pose2 slot : {Pose2{3.5, 1.5, 0.0}, Pose2{9.0, 2.5, 0.0}}) {
    for (const double facing : {1.0, -1.0}) {
      bool crossed = false;
      for (const RoadmapNode& n : prm.roadmap().nodes())
        crossed = crossed || (std::abs(n.q.x - slot.x) < 0.1 && std::abs(n.q.y - slot.y) < 0.03 &&
                              facing * std::cos(n.q.yaw) > 0.99);
      EXPECT_TRUE(crossed) << "no crossing at (" << slot.x << ", " << slot.y << ") facing "
                           << (facing > 0 ? "east" : "west");
    }
  }
}

TEST(RegraspPlanner, VisibilityPhaseSaysWhyItEnded) {
  const Scene scene = loadScene(test::sourceFile("scenes/two_passages.json"));
  const CollisionWorld world(scene);
  const MotionValidator validator(world);
  const ReedsSheppSteering steering(scene.planner.turning_radius);
  const auto end = [&](int stop, int cap) {
    RegraspSettings settings;
    settings.visibility_stop = stop;
    settings.visibility_max_nodes = cap;
    VisibilityPrm prm(scene, world, validator, steering, settings, nullptr);
    Rng rng(5);
    EXPECT_EQ(prm.stopReason(), nullptr);
    for (int i = 0; i < 100000 && prm.step(rng);) ++i;
    return std::string(prm.stopReason() ? prm.stopReason() : "none");
  };
  EXPECT_EQ(end(1000000, 60), "node cap");
  EXPECT_EQ(end(3, 1000000), "rule");
  // The plan's statistics carry it.
  const Outcome out = plan("open_room", 1);
  const std::string reason = out.plan.stats["visibility_end"].get<std::string>();
  EXPECT_TRUE(reason == "rule" || reason == "node cap") << reason;
  EXPECT_EQ(plan("open_room", 1, PlannerMethod::DiffusionOnly).plan.stats["visibility_end"],
            "skipped");
}

TEST(RegraspPlanner, OptimizationOnlyShortensAndStaysValid) {
  const Outcome out = plan("two_passages", 3);
  ASSERT_EQ(out.plan.status, PlanStatus::Solved);
  const double before = out.plan.stats["unoptimized_length_m"].get<double>();
  const double after = out.plan.stats["optimized_length_m"].get<double>();
  EXPECT_LE(after, before);
  EXPECT_GT(out.plan.stats["shortcuts"].get<int>(), 0);
  EXPECT_TRUE(out.report.valid());
}

}  // namespace
}  // namespace pivot

namespace pivot {
namespace {

bool sameCurve(const PlanarPath& a, const PlanarPath& b) {
  if (std::abs(a.length() - b.length()) > 1e-9) return false;
  for (int k = 0; k <= 40; ++k) {
    const double s = a.length() * k / 40.0;
    const Pose2 p = a.at(s), q = b.at(s);
    if (std::hypot(p.x - q.x, p.y - q.y) > 1e-9 || angleDistance(p, q) > 1e-9) return false;
  }
  return true;
}

TEST(PlanarPath, ReversedIsTheSameMotionBackwards) {
  const ReedsSheppSteering rs(0.5);
  const PlanarPath p = rs.path({0.0, 0.0, 0.0}, {1.0, 2.0, 2.0});
  const PlanarPath back = p.reversed();
  EXPECT_NEAR(back.length(), p.length(), 1e-12);
  for (int k = 0; k <= 20; ++k) {
    const double s = p.length() * k / 20.0;
    const Pose2 a = p.at(s), b = back.at(p.length() - s);
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, b.y, 1e-9);
    EXPECT_NEAR(angleDistance(a, b), 0.0, 1e-9);
  }
  EXPECT_TRUE(sameCurve(back.reversed(), p));
}

// Reeds-Shepp ties: the shortest path from b to a is not always the path from a to b walked
// backwards. A transfer walked against the direction its edge was made must follow the curve
// that was checked, not another one of the same length.
TEST(MultiplexedRoadmaps, TransferAgainstAnEdgeFollowsTheCheckedCurve) {
  const Scene scene = loadScene(test::sourceFile("scenes/open_room.json"));
  const ReedsSheppSteering rs(scene.planner.turning_radius);
  const CollisionWorld world(scene);
  const MotionValidator validator(world);
  const WalkingSteering walking(
      WalkingSettings{scene.planner.walk_turning_radius, scene.planner.walk_linear_max, 0.3});
  const WalkRoadmap walks(scene, world, validator, walking);
  const RegraspSettings settings;
  const int g = 0;
  const Pose2 edgeInObject = compose(scene.grasps[0], edgeInRobotFrame(scene.robot));
  // Box poses in the room whose edge frames' shortest paths are not reverses of each other,
  // and which the grasp's roadmap joins.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(1.0, 7.0), y(1.0, 4.0), d(-0.5, 0.5), yaw(-3.1, 3.1);
  for (int i = 0; i < 200000; ++i) {
    const Pose2 qa = compose({x(rng), y(rng), yaw(rng)}, inverse(edgeInObject));
    const Pose2 qb = compose(compose(qa, edgeInObject), {d(rng), d(rng), yaw(rng)});
    const Pose2 ea = edgePoseForGrasp(scene, qa, g), eb = edgePoseForGrasp(scene, qb, g);
    if (sameCurve(rs.path(ea, eb), rs.path(eb, ea).reversed())) continue;
    MultiplexedRoadmaps roadmaps(scene, world, validator, rs, walking, walks, settings, nullptr);
    roadmaps.addObjectConfig(qa, NodeKind::Guard);
    roadmaps.addObjectConfig(qb, NodeKind::Guard);
    const Roadmap& r = roadmaps.graspRoadmap(g);
    if (r.edgeCount() != 1) continue;
    const RoadmapEdge& e = r.edge(0);
    const PlanarPath made = rs.path(edgePoseForGrasp(scene, r.node(e.a).q, g),
                                    edgePoseForGrasp(scene, r.node(e.b).q, g));
    EXPECT_TRUE(sameCurve(roadmaps.transferPath(g, e.a, e.b), made));
    EXPECT_TRUE(sameCurve(roadmaps.transferPath(g, e.b, e.a), made.reversed()));
    // The shortest path steered the other way is another curve.
    EXPECT_FALSE(sameCurve(rs.path(edgePoseForGrasp(scene, r.node(e.b).q, g),
                                   edgePoseForGrasp(scene, r.node(e.a).q, g)),
                           made.reversed()));
    return;
  }
  FAIL() << "no joined pair of poses with a Reeds-Shepp tie";
}

}  // namespace
}  // namespace pivot
