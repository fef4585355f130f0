#include "robot/SceneRobot.h"

#include "error/InputError.h"
#include "scene/SceneJson.h"

namespace pivot {

RobotModel loadSceneRobot(const Scene& scene) {
  const auto found = [&](const char* field, const std::string& name) {
    const auto path = resolveScenePath(scene, name);
    if (!path)
      throw InputError(scene.source.string() + ": " + field + ": file '" + name + "' not found");
    return *path;
  };
  const std::filesystem::path urdf = found("robot.model", scene.robot.model);
  if (scene.robot.profile.empty()) return RobotModel::load(urdf);
  return RobotModel::load(urdf, found("robot.profile", scene.robot.profile));
}

}  // namespace pivot
