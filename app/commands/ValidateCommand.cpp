#include <iostream>
#include <memory>

#include "Command.h"
#include "SceneLoading.h"
#include "plan/PlanJson.h"
#include "plan/PlanValidator.h"

namespace pivot::app {

void addValidateCommand(CLI::App& app, CommandRun& run) {
  auto sceneFile = std::make_shared<std::string>();
  auto planFile = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("validate",
                                     "Check a plan against its scene, independently of the planner "
                                     "(exit 0 valid, 1 not valid, 2 bad input)");
  sub->add_option("SCENE", *sceneFile, "pivot-scene/1 file")->required();
  sub->add_option("PLAN", *planFile, "pivot-plan/1 file")->required();
  sub->callback([&run, sceneFile, planFile] {
    run = [sceneFile, planFile] {
      auto loaded = loadCheckedScene(*sceneFile, std::cerr, true);
      if (!loaded) return static_cast<int>(kBadInput);
      Plan plan;
      try {
        plan = loadPlan(*planFile);
      } catch (const InputError& e) {
        std::cerr << e.what() << "\n";
        return static_cast<int>(kBadInput);
      }
      warnIfOtherScene(*planFile, plan.scene, loaded->scene, std::cerr);
      const PlanReport report = validatePlan(loaded->scene, loaded->world, plan);
      if (!report.valid()) {
        std::cout << *planFile << ": not valid: " << report.violation->describe() << "\n";
        return static_cast<int>(kNotSolved);
      }
      std::cout << *planFile << ": valid: " << report.summary() << "\n";
      return static_cast<int>(kOk);
    };
  });
}

}  // namespace pivot::app
