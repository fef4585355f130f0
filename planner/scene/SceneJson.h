#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "scene/JsonReader.h"
#include "scene/Scene.h"

namespace pivot {

inline constexpr const char* kSceneFormat = "pivot-scene/1";

/// Reads a pivot-scene/1 file. Throws InputError naming the file, the JSON path and the problem.
/// Geometry checks that need the collision world are in collision/SceneCheck.h.
Scene loadScene(const std::filesystem::path& file);
/// Reads a scene from a parsed document; `file` names it in errors and anchors relative paths.
Scene parseScene(const Json& doc, const std::filesystem::path& file);

/// The scene as a pivot-scene/1 document, with every unknown field it was loaded with.
Json sceneToJson(const Scene& scene);
/// Saves atomically (temporary file, then rename). Throws InputError when it cannot.
void saveScene(const Scene& scene, const std::filesystem::path& file);

/// Finds a file named in a scene: relative paths are tried against the scene file's folder and
/// each folder above it (so scenes/x.json finds assets/...), then the working directory.
std::optional<std::filesystem::path> resolveScenePath(const Scene& scene, const std::string& file);
/// The same search beside any file (`source`; none when empty): a motion's robot model.
std::optional<std::filesystem::path> findBeside(const std::filesystem::path& source,
                                                const std::string& file);

/// Makes the scene's file names (robot.model, mesh obstacles' files) name the same files from
/// `file` as they do from the scene's own file, before it is saved there: a relative name that
/// finds the same file beside `file` or in a folder above it stays as it is; one that would not
/// becomes the absolute path of the file it names. Names that find nothing stay. Sets
/// scene.source to `file`.
void moveScene(Scene& scene, const std::filesystem::path& file);

/// Recomputes the face grasps after the object size or the robot footprint changed.
void recomputeFaceGrasps(Scene& scene);

}  // namespace pivot
