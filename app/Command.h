#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace pivot::app {

/// Exit codes shared by every subcommand.
enum ExitCode : int {
  kOk = 0,
  kNotSolved = 1,  ///< also: a plan or motion that is not valid
  kBadInput = 2,
  kNoDisplay = 3,
};

/// A subcommand registers its options on `app` and sets `run` when it is chosen.
using CommandRun = std::function<int()>;
using AddCommand = void (*)(CLI::App& app, CommandRun& run);

void addBenchCommand(CLI::App& app, CommandRun& run);
void addCheckCommand(CLI::App& app, CommandRun& run);
void addDemoCommand(CLI::App& app, CommandRun& run);
void addExportCommand(CLI::App& app, CommandRun& run);
void addGuiCommand(CLI::App& app, CommandRun& run);
void addMotionCommand(CLI::App& app, CommandRun& run);
void addPlanCommand(CLI::App& app, CommandRun& run);
void addRenderCommand(CLI::App& app, CommandRun& run);
void addSimulateCommand(CLI::App& app, CommandRun& run);
void addSteerCommand(CLI::App& app, CommandRun& run);
void addValidateCommand(CLI::App& app, CommandRun& run);

}  // namespace pivot::app
