#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "Palette.h"
#include "geometry/Pose2.h"

namespace pivot::render {

/// A vertex of triangles and lines: world position, normal (zero for unlit geometry such as
/// floor markings) and straight-alpha colour.
struct Vertex {
  float x, y, z;
  float nx, ny, nz;
  float r, g, b, a;
};

/// Marker shapes drawn as screen-aligned point sprites, a fixed size in pixels at any zoom.
enum class MarkerShape : int { Disc = 0, Square = 1, Diamond = 2, Triangle = 3, Ring = 4 };

struct MarkerVertex {
  float x, y, z;
  float r, g, b, a;
  float size;   ///< pixels across
  float shape;  ///< a MarkerShape
};

/// Geometry in drawing order, CPU side: triangles, 1-pixel lines and point markers. Floor
/// markings are flat quads (unlit, normal zero) at a small height `z`, so their width in
/// meters follows the camera while glLineWidth stays 1 as core contexts allow.
struct DrawList {
  std::vector<Vertex> triangles;  ///< three per triangle
  std::vector<Vertex> lines;      ///< two per line
  std::vector<MarkerVertex> markers;

  void clear();
  bool empty() const { return triangles.empty() && lines.empty() && markers.empty(); }

  // Flat floor markings at height z, unlit.
  void triangle(double ax, double ay, double bx, double by, double cx, double cy, Rgba c,
                double z = 0.0);
  /// A filled rectangle of size sx x sy centred at `pose`, turned by its yaw.
  void rect(const Pose2& pose, double sx, double sy, Rgba c, double z = 0.0);
  /// Four bands inside the rectangle's edge, so the outline never pokes out of the shape.
  void rectOutline(const Pose2& pose, double sx, double sy, double width, Rgba c, double z = 0.0);
  /// A band `width` wide from a to b, extended half a width at both ends so polylines join.
  void segment(double ax, double ay, double bx, double by, double width, Rgba c, double z = 0.0);
  void disc(double x, double y, double radius, Rgba c, double z = 0.0);

  void line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgba c);
  void marker(double x, double y, double z, MarkerShape shape, double sizePx, Rgba c);

  // Solid, lit bodies.
  /// A triangle with its face normal.
  void litTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   Rgba colour);
  /// A box of full sizes `size` placed by `pose` (centre and axes).
  void box(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size, Rgba c);
  /// A cylinder along the pose's z axis, centred at its origin.
  void cylinder(const Eigen::Isometry3d& pose, double radius, double length, Rgba c);
  void sphere(const Eigen::Isometry3d& pose, double radius, Rgba c);
};

}  // namespace pivot::render
