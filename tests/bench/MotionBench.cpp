// Whole-body motion generation against the motion's own duration: each benchmark makes the
// motion of one plan (pivoting sequences, footsteps, ZMP preview control, the IK at every frame
// and the final checks) and reports realtime_factor = motion duration / generation time.
// Target: at least 10 on one core for two_passages seed 1 (see docs/benchmarks.md).

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "collision/CollisionWorld.h"
#include "motion/MotionGenerator.h"
#include "pipeline/PlanningRun.h"
#include "plan/PlanJson.h"
#include "robot/RobotModel.h"
#include "scene/SceneJson.h"

namespace {

std::filesystem::path source(const std::string& relative) {
  return std::filesystem::path(PIVOT_SOURCE_DIR) / relative;
}

const pivot::RobotModel& hrp2() {
  static const pivot::RobotModel model = pivot::RobotModel::load(source("assets/hrp2/hrp2.urdf"));
  return model;
}

/// Generates the motion of `plan` once per iteration and reports its figures.
void runMotion(benchmark::State& state, const pivot::Scene& scene, const pivot::Plan& plan) {
  const pivot::CollisionWorld world(scene);
  double seconds = 0.0, duration = 0.0, frames = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const pivot::MotionResult r = pivot::generateMotion(scene, plan, hrp2(), world);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!r.ok) {
      state.SkipWithError(r.message.c_str());
      return;
    }
    duration = r.motion.summary.duration_s;
    frames = static_cast<double>(r.motion.frames.size());
  }
  const double perRun = seconds / static_cast<double>(state.iterations());
  state.counters["motion_s"] = duration;
  state.counters["generation_s"] = perRun;
  state.counters["us_per_frame"] = perRun / frames * 1e6;
  state.counters["realtime_factor"] = duration / perRun;
}

/// two_passages planned with seed 1, as the tests plan it: three regrasps, an 11-minute motion.
void BM_MotionTwoPassages(benchmark::State& state) {
  static const pivot::Scene scene = pivot::loadScene(source("scenes/two_passages.json"));
  static const pivot::Plan plan = [] {
    pivot::RegraspSettings settings;
    settings.seed = 1;
    settings.time_limit_s = scene.planner.time_limit_s;
    pivot::RegraspPlanner planner(scene, settings);
    return pivot::runPlanning(planner, scene, settings).plan;
  }();
  runMotion(state, scene, plan);
}

/// The hand-made corridor plan (two transfers, one walk): small enough for a smoke test.
void BM_MotionCorridor(benchmark::State& state) {
  static const pivot::Scene scene = pivot::loadScene(source("tests/data/corridor.json"));
  static const pivot::Plan plan = pivot::loadPlan(source("tests/data/corridor_plan.json"));
  runMotion(state, scene, plan);
}

BENCHMARK(BM_MotionTwoPassages)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_MotionCorridor)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
