// The physics replay against real time: each benchmark makes the motion of one plan, then
// replays it in MuJoCo (1 ms steps, the replay's measurements included) and reports
// realtime_factor = simulated seconds / wall time, on one core (see docs/benchmarks.md).

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "collision/CollisionWorld.h"
#include "motion/MotionGenerator.h"
#include "pipeline/PlanningRun.h"
#include "robot/RobotModel.h"
#include "scene/SceneJson.h"
#include "simulate/PhysicsReplay.h"

namespace {

std::filesystem::path source(const std::string& relative) {
  return std::filesystem::path(PIVOT_SOURCE_DIR) / relative;
}

const pivot::RobotModel& hrp2() {
  static const pivot::RobotModel model = pivot::RobotModel::load(source("assets/hrp2/hrp2.urdf"));
  return model;
}

/// Plans `scene` with seed 1 and makes its motion (not timed), then replays it once per
/// iteration, closed loop (the default, with or without the balance stabilizer) or open loop.
void runReplay(benchmark::State& state, const std::string& scenePath, bool closedLoop = true,
               bool stabilize = true) {
  const pivot::Scene scene = pivot::loadScene(source(scenePath));
  pivot::RegraspSettings settings;
  settings.seed = 1;
  settings.time_limit_s = scene.planner.time_limit_s;
  pivot::RegraspPlanner planner(scene, settings);
  const pivot::Plan plan = pivot::runPlanning(planner, scene, settings).plan;
  const pivot::CollisionWorld world(scene);
  const pivot::MotionResult motion = pivot::generateMotion(scene, plan, hrp2(), world);
  if (!motion.ok) {
    state.SkipWithError(motion.message.c_str());
    return;
  }
  pivot::PhysicsSettings physics = pivot::physicsFor(scene);
  physics.closed_loop = closedLoop;
  physics.stabilize = stabilize;
  double wall = 0.0, simulated = 0.0;
  for (auto _ : state) {
    const pivot::SimulationResult r = pivot::simulateMotion(hrp2(), scene, motion.motion, physics);
    wall += r.wall_time_s;
    simulated += r.simulated_s;
    state.counters["passed"] = r.ok ? 1 : 0;
  }
  state.counters["simulated_s"] = simulated / static_cast<double>(state.iterations());
  state.counters["realtime_factor"] = simulated / wall;
}

/// The 0.6 m push of tests/data: 25.6 s of motion, replayed to its end.
void BM_SimulateShortPush(benchmark::State& state) {
  runReplay(state, "tests/data/short_push.json");
}

/// The same open loop: what the feedback costs.
void BM_SimulateShortPushOpenLoop(benchmark::State& state) {
  runReplay(state, "tests/data/short_push.json", false);
}

/// The same closed loop without the balance stabilizer: what the stabilizer costs.
void BM_SimulateShortPushNoStabilizer(benchmark::State& state) {
  runReplay(state, "tests/data/short_push.json", true, false);
}

/// one_passage, 294 s: replayed to its end, or until it fails (`passed` says which).
void BM_SimulateOnePassage(benchmark::State& state) {
  runReplay(state, "scenes/one_passage.json");
}

BENCHMARK(BM_SimulateShortPush)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_SimulateShortPushOpenLoop)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_SimulateShortPushNoStabilizer)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_SimulateOnePassage)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
