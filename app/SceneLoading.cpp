#include "SceneLoading.h"

#include <ostream>

#include "collision/SceneCheck.h"
#include "scene/SceneJson.h"

namespace pivot::app {

std::optional<LoadedScene> loadCheckedScene(const std::filesystem::path& file, std::ostream& err,
                                            bool quiet) {
  try {
    Scene scene = loadScene(file);
    CollisionWorld world(scene);
    bool failed = false;
    for (const SceneProblem& p : checkScene(scene, world)) {
      if (p.error || !quiet) err << p.format(scene) << "\n";
      failed = failed || p.error;
    }
    if (failed) return std::nullopt;
    world.resetCounters();
    return LoadedScene{std::move(scene), std::move(world)};
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return std::nullopt;
  }
}

void warnIfOtherScene(const std::string& file, const std::string& madeFor, const Scene& scene,
                      std::ostream& err) {
  if (madeFor != scene.name)
    err << "warning: " << file << " was made for the scene '" << madeFor << "', not '" << scene.name
        << "'\n";
}

std::filesystem::path findProjectFile(const std::filesystem::path& file) {
  std::error_code ec;
  if (file.is_absolute() || std::filesystem::exists(file, ec)) return file;
  const std::filesystem::path inSource = std::filesystem::path(PIVOT_SOURCE_DIR) / file;
  if (std::filesystem::exists(inSource, ec)) return inSource;
  // Installed: <prefix>/bin/pivot beside <prefix>/share/pivot.
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed =
        exe.parent_path().parent_path() / "share" / "pivot" / file;
    if (std::filesystem::exists(installed, ec)) return installed;
  }
  return file;
}

}  // namespace pivot::app
