#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "collision/CollisionWorld.h"
#include "scene/Scene.h"

namespace pivot::app {

/// A scene read, built into a collision world and checked.
struct LoadedScene {
  Scene scene;
  CollisionWorld world;
};

/// Loads and checks a scene. Prints every problem, one line each, to `err`; returns nothing when
/// there was an error (the caller exits with kBadInput). Warnings are printed unless `quiet`.
std::optional<LoadedScene> loadCheckedScene(const std::filesystem::path& file, std::ostream& err,
                                            bool quiet = false);

/// Warns on `err` when `file` (a plan or a trace) says it was made for a scene of another name
/// than `scene`'s: it may still fit (a renamed scene), so this is not an error.
void warnIfOtherScene(const std::string& file, const std::string& madeFor, const Scene& scene,
                      std::ostream& err);

/// Finds a file of the project (a reference scene, an asset): as given, else in the source tree
/// this executable was built from, else in <prefix>/share/pivot beside an installed executable.
std::filesystem::path findProjectFile(const std::filesystem::path& file);

}  // namespace pivot::app
