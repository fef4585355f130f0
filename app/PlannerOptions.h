#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "SettingOptions.h"
#include "regrasp/PlannerSettings.h"
#include "scene/Scene.h"

namespace pivot::app {

/// Planner options shared by `pivot plan`, `pivot bench` and the GUI's planner panel.
struct PlannerOptions {
  std::optional<std::uint64_t> seed;
  std::optional<double> time_limit_s;
  std::string method = "full";  ///< checked against plannerMethods() when parsed
  std::vector<std::string> without;
  bool no_optimize = false;
  GivenSettings settings;  ///< of regraspSettingsTable()

  /// Adds --planner, --without, --time-limit, --no-optimize, one option per setting of
  /// regraspSettingsTable() (--visibility-stop, ...), and --seed when asked.
  void addTo(CLI::App& app, bool withSeed);
  /// The settings for `scene`: its own (sceneRegraspSettings), overridden by the options given.
  RegraspSettings settingsFor(const Scene& scene) const;
};

}  // namespace pivot::app
