#include "PlannerOptions.h"

#include <cstdint>
#include <limits>

#include "OptionChecks.h"

namespace pivot::app {

PlannerMethod parseMethod(const std::string& name) {
  if (name == "diffusion-only") return PlannerMethod::DiffusionOnly;
  if (name == "prm-only") return PlannerMethod::PrmOnly;
  return PlannerMethod::Full;
}

void PlannerOptions::addTo(CLI::App& app, bool withSeed) {
  if (withSeed)
    app.add_option("--seed", seed, "random seed (default: the scene's planner.seed)")
        ->check(integerIn(0, std::numeric_limits<std::uint64_t>::max()));
  app.add_option("--time-limit", time_limit_s,
                 "seconds (default: the scene's planner.time_limit_s)")
      ->check(positiveUpTo(86400.0));
  app.add_option("--planner", method,
                 "full: visibility PRM, multiplexing, diffusion; diffusion-only: no visibility "
                 "preprocessing; prm-only: no diffusion")
      ->check(CLI::IsMember({"full", "diffusion-only", "prm-only"}))
      ->capture_default_str();
  app.add_flag("--no-optimize", no_optimize, "skip path optimization");
  app.add_option(
         "--visibility-stop", visibility_stop,
         "the visibility PRM stops after this many samples in a row add no guard (default 200)")
      ->check(integerIn(1, 1000000000));
}

RegraspSettings PlannerOptions::settingsFor(const Scene& scene) const {
  RegraspSettings s;
  s.method = parseMethod(method);
  s.seed = seed.value_or(scene.planner.seed);
  s.time_limit_s = time_limit_s.value_or(scene.planner.time_limit_s);
  s.optimize = !no_optimize;
  if (visibility_stop) s.visibility_stop = *visibility_stop;
  return s;
}

}  // namespace pivot::app
