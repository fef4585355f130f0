#pragma once

#include <Eigen/Core>

#include "CameraView.h"
#include "RenderContext.h"
#include "scene/Scene.h"

namespace pivot::render {

/// A perspective camera on a sphere around a target point: azimuth about the vertical (0 looks
/// along +x), elevation above the floor, distance from the target.
struct OrbitCamera {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double azimuth = 0.0;    ///< radians
  double elevation = 0.6;  ///< radians above the horizon
  double distance = 10.0;  ///< meters
  double fovY = 0.7;       ///< vertical field of view, radians
  Size viewport;

  /// Looks at the middle of `bounds` from the south (a little west) and above, close enough that
  /// the whole floor (and things on it up to `height`) fills the picture.
  static OrbitCamera frame(const Bounds& bounds, Size viewport, double height = 1.5);

  Eigen::Vector3d eye() const;
  CameraView view() const;
  /// The ray through a pixel (row 0 at the top): origin at the eye, unit direction.
  void ray(double px, double py, Eigen::Vector3d& origin, Eigen::Vector3d& direction) const;
};

}  // namespace pivot::render
