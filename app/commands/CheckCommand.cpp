#include <iostream>
#include <memory>

#include "Command.h"
#include "SceneLoading.h"
#include "SceneSummary.h"

namespace pivot::app {

void addCheckCommand(CLI::App& app, CommandRun& run) {
  auto file = std::make_shared<std::string>();
  auto vertices = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand(
      "check", "Load a scene, check it and print a summary (exit 2 when it is bad)");
  sub->add_option("SCENE", *file, "pivot-scene/1 file")->required();
  sub->add_flag("--vertices", *vertices, "print every footprint outline's vertices too");
  sub->callback([&run, file, vertices] {
    run = [file, vertices] {
      auto loaded = loadCheckedScene(*file, std::cerr);
      if (!loaded) return static_cast<int>(kBadInput);
      printSceneSummary(*loaded, std::cout);
      printFootprints(*loaded, *vertices, std::cout);
      std::cout << "ok\n";
      return static_cast<int>(kOk);
    };
  });
}

}  // namespace pivot::app
