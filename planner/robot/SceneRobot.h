#pragma once

#include "robot/RobotModel.h"
#include "scene/Scene.h"

namespace pivot {

/// The robot a scene names: the URDF of its `robot.model`, with the profile of its
/// `robot.profile` or, when the scene names none, the one beside the URDF. Relative names are
/// found as resolveScenePath finds them. Throws InputError "scene: robot.model: file 'x' not
/// found" (or robot.profile), or the URDF's and the profile's own errors.
RobotModel loadSceneRobot(const Scene& scene);

}  // namespace pivot
