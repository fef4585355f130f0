// The shortest path OMPL finds for the box alone (Reeds-Shepp curves of its centre, RRT* for a
// given time), against the box path of our plans: the box alone is a lower bound for the box
// carried, so the ratio says how far our plans are from the best a carried box could do.
// Usage: pivot_box_path_oracle SECONDS RUNS SCENE...  (prints one line per scene)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "collision/Assembly.h"
#include "collision/CollisionWorld.h"
#include "pipeline/PlanningRun.h"
#include "plan/PlanValidator.h"
#include "scene/SceneJson.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

double omplBoxPath(const pivot::Scene& scene, const pivot::CollisionWorld& world, double seconds) {
  auto space = std::make_shared<ob::ReedsSheppStateSpace>(scene.planner.turning_radius);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, scene.bounds.xmin);
  bounds.setHigh(0, scene.bounds.xmax);
  bounds.setLow(1, scene.bounds.ymin);
  bounds.setHigh(1, scene.bounds.ymax);
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  const pivot::Assembly box = pivot::objectAssembly(scene);
  setup.setStateValidityChecker([&](const ob::State* s) {
    const auto* q = s->as<ob::SE2StateSpace::StateType>();
    return space->satisfiesBounds(s) && !world.collides(box, {q->getX(), q->getY(), q->getYaw()});
  });
  // About 5 mm between checks along a motion: the slots leave the box 3 cm each side.
  setup.getSpaceInformation()->setStateValidityCheckingResolution(5e-3 / space->getMaximumExtent());
  ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
  start->setXY(scene.start.x, scene.start.y);
  start->setYaw(scene.start.yaw);
  goal->setXY(scene.goal.x, scene.goal.y);
  goal->setYaw(scene.goal.yaw);
  setup.setStartAndGoalStates(start, goal);
  setup.setPlanner(std::make_shared<og::RRTstar>(setup.getSpaceInformation()));
  setup.solve(seconds);
  return setup.haveExactSolutionPath() ? setup.getSolutionPath().length() : -1.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s SECONDS RUNS SCENE...\n", argv[0]);
    return 2;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const double seconds = std::atof(argv[1]);
  const int runs = std::atoi(argv[2]);
  try {
    for (int i = 3; i < argc; ++i) {
      const pivot::Scene scene = pivot::loadScene(argv[i]);
      const pivot::CollisionWorld world(scene);
      const double bound = omplBoxPath(scene, world, seconds);
      std::vector<double> ours;
      for (int seed = 1; seed <= runs; ++seed) {
        pivot::RegraspSettings settings;
        settings.seed = static_cast<std::uint64_t>(seed);
        pivot::RegraspPlanner planner(scene, settings);
        const pivot::Plan plan = pivot::runPlanning(planner, scene, settings).plan;
        if (plan.status == pivot::PlanStatus::Solved)
          ours.push_back(pivot::validatePlan(scene, world, plan).object_path_m);
      }
      std::sort(ours.begin(), ours.end());
      const double median = ours.empty() ? -1.0 : ours[ours.size() / 2];
      std::printf(
          "%s: box alone (RRT*, %.0f s) %.2f m; our box path median %.2f m over %zu "
          "plans (%.2fx)\n",
          scene.name.c_str(), seconds, bound, median, ours.size(),
          bound > 0 ? median / bound : 0.0);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
