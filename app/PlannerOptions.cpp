#include "PlannerOptions.h"

#include <cstdint>
#include <iostream>
#include <limits>

#include "OptionChecks.h"
#include "SettingOptions.h"

namespace pivot::app {

namespace {

void printPlanners(std::ostream& out) {
  out << "methods (--planner NAME):\n";
  for (const MethodInfo& m : plannerMethods())
    out << "  " << m.name << ": " << m.description << "\n";
  out << "additions of full to the paper's method (--without NAME,...):\n";
  for (const AdditionInfo& a : plannerAdditions())
    out << "  " << a.name << ": " << a.description << "\n";
}

}  // namespace

void PlannerOptions::addTo(CLI::App& app, bool withSeed) {
  if (withSeed)
    app.add_option("--seed", seed, "random seed (default: the scene's planner.seed)")
        ->check(integerIn(0, std::numeric_limits<std::uint64_t>::max()));
  app.add_option("--time-limit", time_limit_s,
                 "seconds (default: the scene's planner.time_limit_s)")
      ->check(positiveUpTo(86400.0));
  app.add_option("--planner", method,
                 "planning method: " + methodNames() + "; 'list' describes them and the additions")
      ->each([](const std::string& name) {
        if (name != "list") return;
        printPlanners(std::cout);
        throw CLI::Success();
      })
      ->check(CLI::Validator(
          [](std::string& name) -> std::string {
            if (name == "list" || findMethod(name)) return "";
            return "unknown planner '" + name.substr(0, 40) + "'; the planners are " +
                   methodNames() + " (--planner list describes them)";
          },
          "METHOD"))
      ->capture_default_str();
  app.add_option("--without", without,
                 "turn off additions of the full method, comma separated: " + additionNames())
      ->delimiter(',')
      ->check(CLI::Validator(
          [](std::string& name) -> std::string {
            if (findAddition(name)) return "";
            return "unknown addition '" + name.substr(0, 40) + "'; the additions are " +
                   additionNames();
          },
          "ADDITION"));
  app.add_flag("--no-optimize", no_optimize, "skip path optimization");
  addSettingOptions(app, regraspSettingsTable(), settings);
}

RegraspSettings PlannerOptions::settingsFor(const Scene& scene) const {
  RegraspSettings s = sceneRegraspSettings(scene);
  s.method = findMethod(method).value_or(PlannerMethod::Full);
  for (const std::string& name : without)  // names checked when parsed
    if (const auto a = findAddition(name)) s.without.set(static_cast<std::size_t>(*a));
  if (seed) s.seed = *seed;
  if (time_limit_s) s.time_limit_s = *time_limit_s;
  s.optimize = !no_optimize;
  applySettingOptions(regraspSettingsTable(), settings, s);
  return s;
}

}  // namespace pivot::app
