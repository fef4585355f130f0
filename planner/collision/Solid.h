#pragma once

#include <Eigen/Geometry>

namespace pivot {

/// A convex primitive anywhere in space, such as one collision shape of a robot link.
struct Solid {
  enum class Shape { Box, Cylinder, Sphere };
  Shape shape = Shape::Box;
  /// Box: x, y, z; cylinder: radius, length (axis along z); sphere: radius.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// Radius of the smallest sphere about the solid's origin that holds it.
double boundingRadius(const Solid& s);

/// True when the two solids overlap or touch.
bool solidsTouch(const Solid& a, const Solid& b);

}  // namespace pivot
