#pragma once

#include <string>
#include <vector>

#include "motion/Motion.h"
#include "robot/RobotModel.h"
#include "scene/Scene.h"
#include "simulate/PhysicsSettings.h"

namespace pivot {

/// Names the MJCF description gives to what the replay looks up.
inline constexpr const char* kMujocoFloor = "floor";
inline constexpr const char* kMujocoBox = "box";

/// A MuJoCo model of a scene, as MJCF text.
struct MujocoScene {
  std::string mjcf;
  /// Obstacles the model leaves out, with why ("ramp: not convex, so not simulated ...").
  std::vector<std::string> left_out;
};

/// A joint servo's gains: torque = kp (q_ref - q) + kd (qdot_ref - qdot).
struct ServoGains {
  double kp = 0.0;
  double kd = 0.0;
};

/// The gains of each movable joint, by q index: the leg gains for the joints on the chains from
/// the root to the soles, the others' for the rest. Throws InputError when a sole link is
/// missing.
std::vector<ServoGains> servoGains(const RobotModel& model, const MotionLinks& links,
                                   const PhysicsSettings& settings);

/// The robot on a free-floating root, its links as bodies with the URDF's masses and inertias
/// and its collision shapes as geoms, each movable joint a hinge (or slide) driven by a motor
/// limited to the URDF effort; the box as a free body (`kMujocoBox`) at the origin; the floor
/// plane (`kMujocoFloor`), the scene's box obstacles as static boxes and each convex piece of its
/// mesh obstacles (the parts that share no vertex) as a static mesh; a piece that is not convex
/// is left out, as MuJoCo would collide its convex hull. The robot's geoms
/// collide with the floor and the obstacles only (not with each other or the box: the grasp
/// model joins hands and box); the box collides with the floor and the obstacles.
MujocoScene buildMujocoScene(const RobotModel& model, const Scene& scene,
                             const PhysicsSettings& settings);

}  // namespace pivot
