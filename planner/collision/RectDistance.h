#pragma once

#include <array>

#include "geometry/Pose2.h"

namespace pivot {

/// A rectangle of the floor: centre, heading and half sizes, with its corners and axes cached.
struct FloorRect {
  Pose2 pose;
  double hx = 0.0, hy = 0.0;
  double c = 1.0, s = 0.0;          ///< cos and sin of the heading
  std::array<double, 8> corners{};  ///< x0 y0 x1 y1 ... counter-clockwise
  double minX = 0.0, minY = 0.0, maxX = 0.0, maxY = 0.0;

  static FloorRect make(const Pose2& pose, double sx, double sy);
};

/// Exact distance between two rectangles; 0 when they touch or overlap. Prisms that stand on
/// the floor always overlap in height, so this is also the distance between the prisms.
double rectDistance(const FloorRect& a, const FloorRect& b);

/// Distance from a point to a rectangle given by centre pose and half sizes; 0 inside.
double pointRectDistance(double x, double y, const Pose2& centre, double hx, double hy);

/// True when the rectangles overlap or touch (separating axes).
bool rectsOverlap(const FloorRect& a, const FloorRect& b);

}  // namespace pivot
