#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "DrawList.h"
#include "collision/MeshLoader.h"
#include "geometry/Pose2.h"
#include "motion/Motion.h"
#include "robot/RobotModel.h"
#include "robot/Standing.h"
#include "scene/Scene.h"

namespace pivot::render {

/// A robot's visual shapes, ready to be drawn at any configuration: boxes, cylinders and
/// spheres from the URDF, and mesh files read once through assimp.
class RobotGeometry {
 public:
  /// Reads the model's mesh visuals; throws InputError naming a mesh that cannot be read.
  explicit RobotGeometry(const RobotModel& model);

  /// Appends every visual placed by `linkPoses` (world pose of each link, as
  /// forwardKinematics gives them), lit, in the URDF's colours; links marked in `contacts` (a
  /// mask over the model's links, if given) in the contact colour.
  void build(const std::vector<Eigen::Isometry3d>& linkPoses, DrawList& out,
             const std::vector<bool>* contacts = nullptr) const;
  /// The same at root pose `base` and configuration q (the model's joint order).
  void build(const Eigen::Isometry3d& base, const Eigen::VectorXd& q, DrawList& out) const;
  /// The robot as a whole-body motion's frame has it (joints named by the motion).
  void build(const Motion& motion, const MotionFrame& frame, DrawList& out,
             const std::vector<bool>* contacts = nullptr) const;

 private:
  const RobotModel* model_;
  std::vector<std::vector<TriangleMesh>> meshes_;  ///< [link][visual], empty for primitives
};

/// A physics replay's robot at `frame` in one see-through colour (palette::kSimulated), the
/// box's edges and the measured ZMP (the frame's `zmp`), to draw over the planned robot.
void buildSimulatedBody(const RobotGeometry& robot, const Scene& scene, const Motion& motion,
                        const MotionFrame& frame, DrawList& out);

}  // namespace pivot::render
