// Plans a scene with the installed library and draws it headless: the planner and the
// renderer as a user's program links them.
#include <iostream>

#include "collision/CollisionWorld.h"
#include "pipeline/PlanningRun.h"
#include "plan/PlanValidator.h"
#include "render/OffscreenView.h"
#include "scene/SceneJson.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer SCENE\n";
    return 2;
  }
  try {
    const pivot::Scene scene = pivot::loadScene(argv[1]);
    pivot::RegraspSettings settings;
    settings.seed = 1;
    pivot::RegraspPlanner planner(scene, settings);
    const pivot::PlanningRun run = pivot::runPlanning(planner, scene, settings);
    const pivot::PlanReport report = pivot::validatePlan(scene, planner.world(), run.plan);
    std::cout << scene.name << ": " << pivot::statusName(run.plan.status) << ", "
              << run.plan.regrasps() << " regrasps, " << (report.valid() ? "valid" : "NOT VALID");
    pivot::render::OffscreenView view;
    view.scene = &scene;
    view.world = &planner.world();
    view.plan = &run.plan;
    view.size = {160, 100};
    pivot::render::Image image;
    const pivot::render::Status s = pivot::render::renderOffscreen(view, image);
    std::cout << ", drawn " << (s.ok() ? std::to_string(image.width) + "x" +
                                             std::to_string(image.height)
                                       : "not: " + s.message)
              << "\n";
    return run.plan.status == pivot::PlanStatus::Solved && report.valid() && s.ok() ? 0 : 1;
  } catch (const pivot::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
