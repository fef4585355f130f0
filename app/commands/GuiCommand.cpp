#include <iostream>
#include <memory>
#include <regex>

#include "Command.h"
#include "OptionChecks.h"
#include "SceneLoading.h"
#include "gui/GuiRunners.h"
#include "gui/Shortcuts.h"

namespace pivot::app {

namespace {

struct GuiArgs {
  std::string scene;
  bool headless = false;
  std::string script;
  std::string out = "gui-snapshots";
  std::string size = "1280x800";
  int frames = 0;
  double quitAfter = 0.0;
  bool shortcuts = false;
};

int runGui(const GuiArgs& args) {
  if (args.shortcuts) {
    for (const Shortcut& s : guiShortcuts())
      std::cout << s.input << " | " << s.where << " | " << s.what << "\n";
    return kOk;
  }
  static const std::regex pattern("([0-9]{2,5})x([0-9]{2,5})");
  std::smatch m;
  if (!std::regex_match(args.size, m, pattern)) {
    std::cerr << "pivot gui: --size: expected WxH, two integers from 10 to 99999, got '"
              << args.size << "'\n";
    return kBadInput;
  }
  const render::Size size{std::stoi(m[1].str()), std::stoi(m[2].str())};
  if (size.width < 640 || size.height < 480 || size.width > 8192 || size.height > 8192) {
    std::cerr << "pivot gui: --size: the window must be from 640x480 to 8192x8192, got "
              << args.size << "\n";
    return kBadInput;
  }
  const std::filesystem::path scene = args.scene.empty()
                                          ? findProjectFile("scenes/two_passages.json")
                                          : std::filesystem::path(args.scene);
  if (args.headless) {
    if (args.script.empty()) {
      std::cerr << "pivot gui: --headless needs --script SCRIPT.json\n";
      return kBadInput;
    }
    return runHeadlessGui(scene, args.script, args.out, size, std::cout, std::cerr);
  }
  if (!args.script.empty()) {
    std::cerr << "pivot gui: --script runs only with --headless\n";
    return kBadInput;
  }
  return runDesktopGui(scene, size, args.frames, args.quitAfter, std::cerr);
}

}  // namespace

void addGuiCommand(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<GuiArgs>();
  CLI::App* sub = app.add_subcommand(
      "gui",
      "The interactive tool: edit the scene, plan, step through the roadmaps, play the plan "
      "back (default scene: scenes/two_passages.json); --headless runs a script offscreen");
  sub->add_option("SCENE", args->scene,
                  "pivot-scene/1 file to open (recent files are kept in "
                  "$XDG_CONFIG_HOME/pivot/recent.json, else ~/.config/pivot/recent.json)");
  sub->add_flag("--headless", args->headless,
                "no window: render offscreen through EGL and play --script");
  sub->add_option("--script", args->script, "pivot-gui-script/1 file of actions (headless)");
  sub->add_option("--out", args->out,
                  "folder for the script's snapshots and screenshots (made if missing)")
      ->capture_default_str();
  sub->add_option("--size", args->size, "window size WxH in pixels")->capture_default_str();
  sub->add_option("--frames", args->frames,
                  "quit after this many frames (0: when the user quits); for smoke tests")
      ->check(integerIn(0, 1000000000));
  sub->add_option("--quit-after", args->quitAfter,
                  "quit after this many seconds and say how many frames were drawn (the window "
                  "draws only on input or while something moves); for tests")
      ->check(positiveUpTo(86400.0));
  sub->add_flag("--shortcuts", args->shortcuts,
                "print every key and mouse action (as the F1 overlay lists them) and exit");
  sub->callback([&run, args] { run = [args] { return runGui(*args); }; });
}

}  // namespace pivot::app
