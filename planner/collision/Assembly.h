#pragma once

#include <string>
#include <vector>

#include "geometry/Pose2.h"
#include "scene/Scene.h"

namespace pivot {

/// A rectangle prism standing on the floor, placed in some frame.
struct PrismPart {
  Pose2 pose;  ///< centre of the rectangle
  double sx = 0.0, sy = 0.0, height = 0.0;
};

/// A rigid set of prisms attached to one moving planar frame: the box alone, robot + arms + box
/// while holding, or the robot walking alone.
struct Assembly {
  std::vector<PrismPart> parts;
  /// Largest distance from the frame's origin to any point of the parts, in the plane: how far a
  /// body point can move per radian of turning.
  double radius = 0.0;
};

Assembly makeAssembly(std::vector<PrismPart> parts);
/// The same bodies seen from another frame, given as a pose in the old one.
Assembly reanchored(const Assembly& a, const Pose2& newOrigin);

/// The box alone, in the object frame.
Assembly objectAssembly(const Scene& scene);
/// Robot (stretched by its arms) and box moving as one solid for `grasp`, in the object frame.
Assembly transferAssembly(const Scene& scene, int grasp);
/// transferAssembly seen from the grasp's supporting edge, the frame transfers steer.
Assembly transferAssemblyInEdgeFrame(const Scene& scene, int grasp);
/// Only the robot's holding volume (no box) for `grasp`, in the object frame.
Assembly holdingRobotAssembly(const Scene& scene, int grasp);
/// The robot walking alone, in the robot frame.
Assembly walkingAssembly(const Scene& scene);

/// A prism of the box standing at `object`, for checks of the walking robot against it.
PrismPart objectPrismAt(const Scene& scene, const Pose2& object);

}  // namespace pivot
