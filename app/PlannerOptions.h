#pragma once

#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "regrasp/PlannerSettings.h"
#include "scene/Scene.h"

namespace pivot::app {

/// Planner options shared by `pivot plan`, `pivot bench` and the GUI's planner panel.
struct PlannerOptions {
  std::optional<std::uint64_t> seed;
  std::optional<double> time_limit_s;
  std::string method = "full";
  bool no_optimize = false;
  std::optional<int> visibility_stop;

  /// Adds --planner, --time-limit, --no-optimize, --visibility-stop (and --seed when asked).
  void addTo(CLI::App& app, bool withSeed);
  /// The settings for `scene`: scene values, overridden by the options given.
  RegraspSettings settingsFor(const Scene& scene) const;
};

PlannerMethod parseMethod(const std::string& name);

}  // namespace pivot::app
