#pragma once

#include <string>
#include <vector>

#include "collision/CollisionWorld.h"
#include "scene/Scene.h"

namespace pivot {

/// One finding about a scene: where (JSON path) and what.
struct SceneProblem {
  bool error = true;  ///< false: a warning, the scene can still be planned
  std::string path;
  std::string message;

  /// "file: path: message", as the command line prints it.
  std::string format(const Scene& scene) const;
};

/// The checks that need geometry: start and goal inside the bounds, the box free at both, a
/// grasp whose robot is free at both, and whether the robot model file exists.
std::vector<SceneProblem> checkScene(const Scene& scene, const CollisionWorld& world);

/// The grasps whose robot (holding volume) is collision-free with the box at `object`.
std::vector<int> freeGrasps(const Scene& scene, const CollisionWorld& world, const Pose2& object);

}  // namespace pivot
