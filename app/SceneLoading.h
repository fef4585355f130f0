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

/// Finds a file of the project (a reference scene, an asset): as given, else in the source tree
/// this executable was built from.
std::filesystem::path findProjectFile(const std::filesystem::path& file);

}  // namespace pivot::app
