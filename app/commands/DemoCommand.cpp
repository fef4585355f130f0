#include <iostream>
#include <memory>

#include "Command.h"
#include "SceneLoading.h"
#include "SceneSummary.h"

namespace pivot::app {

void addDemoCommand(CLI::App& app, CommandRun& run) {
  auto file = std::make_shared<std::string>("scenes/two_passages.json");
  CLI::App* sub = app.add_subcommand(
      "demo", "The main job: load the two-passage scene, validate it and print a summary");
  sub->add_option("SCENE", *file, "scene to use")->capture_default_str();
  sub->callback([&run, file] {
    run = [file] {
      auto loaded = loadCheckedScene(findProjectFile(*file), std::cerr);
      if (!loaded) return static_cast<int>(kBadInput);
      printSceneSummary(*loaded, std::cout);
      std::cout << "scene is valid\n";
      return static_cast<int>(kOk);
    };
  });
}

}  // namespace pivot::app
