#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "scene/JsonReader.h"
#include "scene/Scene.h"

namespace pivot {

/// The profile file of a URDF: beside it, its name with `.profile.json` for `.urdf`.
std::filesystem::path profileFileFor(const std::filesystem::path& urdf);

/// The profile of a scene's robot: its `robot.profile`, found like `robot.model`, or else the
/// one beside the URDF. None when the scene names no profile and the URDF, or the file beside
/// it, is not found. Throws InputError "scene: robot.profile: file 'x' not found".
std::optional<std::filesystem::path> sceneProfileFile(const Scene& scene);

/// Reads the planning volumes written in `section` (a scene's `robot` section or a profile's
/// `planning` section) into `robot`: "footprint" [depth, width], "height", "grasp_gap", "hands"
/// [depth, width] and "knees" [depth, width, height]. With `required`, each must be there.
/// `given` is called with each key read.
void readRobotVolumes(const JsonReader& section, RobotSpec& robot, bool required,
                      const std::function<void(const std::string&)>& given = {});

/// The planning volumes of a profile file (its `planning` section), over RobotSpec's others.
/// Throws InputError "file: planning.hands[1]: ...".
RobotSpec readProfileVolumes(const std::filesystem::path& profile);

/// Sets the planning volumes of `to` to those of `from`, its model and profile kept.
void copyRobotVolumes(const RobotSpec& from, RobotSpec& to);

/// Writes into `out` (a scene's robot section) the volumes of `robot` that differ from
/// `defaults` or whose key `given` holds ("footprint", ...).
void writeRobotVolumes(const RobotSpec& robot, const RobotSpec& defaults,
                       const std::function<bool(const std::string&)>& given, Json& out);

}  // namespace pivot
