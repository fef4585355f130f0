// The pivot command line: one executable, one subcommand per job.
#include <iostream>

#include "Command.h"

int main(int argc, char** argv) {
  using namespace pivot::app;
  CLI::App app{
      "Pivot: regrasp planning for pivoting manipulation by a humanoid robot.\n"
      "Plans how HRP-2 moves a bulky box across a cluttered floor by pivoting it, letting\n"
      "go and grasping it again from another side where robot and box cannot pass together."};
  app.set_version_flag("--version", std::string("pivot ") + PIVOT_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  CommandRun run;
  for (AddCommand add : {addDemoCommand, addCheckCommand, addPlanCommand, addBenchCommand,
                         addSteerCommand, addValidateCommand, addRenderCommand, addGuiCommand,
                         addMotionCommand, addSimulateCommand, addExportCommand})
    add(app, run);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  try {
    return run ? run() : kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pivot: " << e.what() << "\n";
    return kBadInput;
  }
}
