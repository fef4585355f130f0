// The full method's additions to the paper's, each turned off alone, and the paper's method
// with none of them: every switch changes what the planner does, and the trace shows it.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "TestFiles.h"
#include "pipeline/PlanningRun.h"
#include "plan/PlanValidator.h"
#include "scene/SceneJson.h"
#include "trace/TraceJson.h"

namespace pivot {
namespace {

struct Outcome {
  Plan plan;
  std::string trace;
  bool valid = false;
};

Outcome plan(const std::string& name, RegraspSettings settings) {
  const Scene scene = loadScene(test::sourceFile("scenes/" + name + ".json"));
  RegraspPlanner planner(scene, settings);
  PlanningRun run = runPlanning(planner, scene, settings);
  Outcome out;
  out.valid = validatePlan(scene, planner.world(), run.plan).valid();
  out.plan = std::move(run.plan);
  out.trace = traceToText(planner.trace(),
                          {scene.name, settings.seed, static_cast<int>(scene.grasps.size()),
                           scene.planner.turning_radius});
  return out;
}

RegraspSettings without(Addition a) {
  RegraspSettings s;
  s.without.set(static_cast<std::size_t>(a));
  return s;
}

TEST(PlannerAdditions, NamesAreUniqueAndFoundAgain) {
  std::set<std::string> names;
  for (const AdditionInfo& a : plannerAdditions()) {
    EXPECT_TRUE(names.insert(a.name).second) << a.name;
    EXPECT_EQ(findAddition(a.name), a.addition);
    EXPECT_STREQ(additionName(a.addition), a.name);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kAdditionCount));
  for (const MethodInfo& m : plannerMethods()) EXPECT_EQ(findMethod(m.name), m.method);
  EXPECT_FALSE(findMethod("astar"));
  EXPECT_FALSE(findAddition("everything"));
}

TEST(PlannerAdditions, EachSwitchChangesTheTrace) {
  // Seed 2: the first path found there has a regrasp that dropRegrasps removes. Seed 6: the
  // optimizer plans a transfer again, shorter.
  const auto seeded = [](std::uint64_t seed, RegraspSettings s) {
    s.seed = seed;
    return s;
  };
  std::map<std::uint64_t, Outcome> full;
  for (std::uint64_t seed : {2, 6}) {
    full[seed] = plan("two_passages", seeded(seed, {}));
    ASSERT_EQ(full[seed].plan.status, PlanStatus::Solved) << full[seed].plan.message;
    EXPECT_TRUE(full[seed].plan.stats["without"].empty());
  }
  for (const AdditionInfo& a : plannerAdditions()) {
    // Below: reachability acts on unsolvable scenes, and without the cap the visibility phase
    // of the full method runs for a minute. No regrasp of two_passages can move (each is where
    // a slot lets the robot reach the box from both sides): PlanOptimizerTest moves one.
    if (a.addition == Addition::Reachability || a.addition == Addition::VisibilityCap ||
        a.addition == Addition::MoveRegrasps)
      continue;
    const std::uint64_t seed = a.addition == Addition::ReplanTransfers ? 6 : 2;
    const Outcome off = plan("two_passages", seeded(seed, without(a.addition)));
    EXPECT_TRUE(off.trace != full[seed].trace) << "without " << a.name;
    EXPECT_EQ(off.plan.stats["without"], Json::array({a.name}));
    if (off.plan.status == PlanStatus::Solved) {
      EXPECT_TRUE(off.valid) << "without " << a.name;
    }
  }
}

TEST(PlannerAdditions, WithoutGapCrossingsTheFirstObjectNodesAreNotAtTheSlots) {
  // With them, the first nodes after start and goal are crossings of the two slots.
  const auto firstGuard = [](const Outcome& run) {
    const Json doc = parseJsonText(run.trace, "t.json");
    for (const Json& e : doc["events"])
      if (e["type"] == "node" && e["roadmap"] == "object" && e["kind"] == "guard")
        return Pose2{e["q"][0].get<double>(), e["q"][1].get<double>(), e["q"][2].get<double>()};
    return Pose2{};
  };
  RegraspSettings fast;
  fast.time_limit_s = 5.0;
  const Pose2 with = firstGuard(plan("two_passages", fast));
  RegraspSettings off = without(Addition::GapCrossings);
  off.time_limit_s = 5.0;
  const Pose2 gapless = firstGuard(plan("two_passages", off));
  EXPECT_TRUE((std::abs(with.x - 3.5) < 1.0 && std::abs(with.y - 1.5) < 0.05) ||
              (std::abs(with.x - 9.0) < 1.0 && std::abs(with.y - 2.5) < 0.05))
      << with.x << ", " << with.y;
  EXPECT_GT(planarDistance(with, gapless), 0.1);
}

TEST(PlannerAdditions, WithoutTheCapTheRuleEndsTheVisibilityPhase) {
  RegraspSettings capped;
  capped.visibility_stop = 30;
  capped.visibility_max_nodes = 20;
  RegraspSettings rule = capped;
  rule.without.set(static_cast<std::size_t>(Addition::VisibilityCap));
  const Outcome withCap = plan("open_room", capped);
  const Outcome withoutCap = plan("open_room", rule);
  EXPECT_EQ(withCap.plan.stats["visibility_end"], "node cap");
  EXPECT_NE(withCap.trace.find("visibility ended at the cap of 20 guards and connectors"),
            std::string::npos);
  EXPECT_EQ(withoutCap.plan.stats["visibility_end"], "rule");
  EXPECT_GT(withoutCap.plan.stats["visibility_nodes"].get<int>(), 20);
}

TEST(PlannerAdditions, WithoutReachabilityAnUnreachableGoalRunsToTheLimit) {
  RegraspSettings off = without(Addition::Reachability);
  off.time_limit_s = 1.0;
  const Outcome run = plan("unreachable", off);
  // Planning goes on until the limit (how far it gets in 1 s depends on the machine: under the
  // sanitizers on a busy one, not past the walking roadmap).
  EXPECT_EQ(run.plan.status, PlanStatus::Timeout) << run.plan.message;
  EXPECT_EQ(run.plan.message.rfind("unreachable:", 0), std::string::npos) << run.plan.message;
}

TEST(PlannerAdditions, WithoutMotionTimeTheSearchWeighsMetres) {
  // The solution event carries the search's cost: seconds of motion, or metres travelled.
  const auto cost = [](const Outcome& run) {
    const Json doc = parseJsonText(run.trace, "t.json");
    for (const Json& e : doc["events"])
      if (e["type"] == "solution") return e["length"].get<double>();
    return -1.0;
  };
  const Outcome seconds = plan("one_passage", RegraspSettings{});
  const Outcome metres = plan("one_passage", without(Addition::MotionTime));
  ASSERT_EQ(metres.plan.status, PlanStatus::Solved) << metres.plan.message;
  // One regrasp alone costs 22.8 s of grasp changes; the whole path is some 16 m.
  EXPECT_GT(cost(seconds), 100.0);
  EXPECT_LT(cost(metres), 40.0);
}

TEST(PlannerAdditions, PaperMethodRunsNoneAndStopsByTheRule) {
  RegraspSettings paper;
  paper.method = PlannerMethod::Paper;
  const Outcome run = plan("open_room", paper);
  ASSERT_EQ(run.plan.status, PlanStatus::Solved) << run.plan.message;
  EXPECT_TRUE(run.valid);
  EXPECT_EQ(run.plan.stats["method"], "paper");
  EXPECT_EQ(run.plan.stats["without"].size(), static_cast<std::size_t>(kAdditionCount));
  EXPECT_EQ(run.plan.stats["visibility_end"], "rule");
  EXPECT_NE(run.trace.find("visibility ended by the rule"), std::string::npos);
  // FindPath after each object node: the solution comes while seeding, before the diffusion.
  const Json doc = parseJsonText(run.trace, "t.json");
  std::string phase;
  for (const Json& e : doc["events"]) {
    if (e["type"] == "phase") phase = e["phase"];
    if (e["type"] == "solution") {
      EXPECT_EQ(phase, "seeding");
    }
  }
}

}  // namespace
}  // namespace pivot
