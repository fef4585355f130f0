#pragma once

#include <vector>

#include "Palette.h"
#include "Status.h"
#include "TopCamera.h"
#include "plan/Plan.h"
#include "scene/Scene.h"

namespace pivot::render {

/// One vertex of the top view: a floor point and its colour.
struct ColoredVertex {
  float x, y;
  float r, g, b, a;
};

/// Triangles in drawing order (later ones on top). Lines are thin quads, so their width in
/// pixels does not depend on what glLineWidth a core context allows.
struct TriangleList {
  std::vector<ColoredVertex> vertices;  ///< three per triangle

  void triangle(double ax, double ay, double bx, double by, double cx, double cy, Rgba c);
  /// A filled rectangle of size sx x sy centred at `pose`, turned by its yaw.
  void rect(const Pose2& pose, double sx, double sy, Rgba c);
  void rectOutline(const Pose2& pose, double sx, double sy, double width, Rgba c);
  void segment(double ax, double ay, double bx, double by, double width, Rgba c);
  void disc(double x, double y, double radius, Rgba c);
};

/// Builds the top view of a scene and, when given, its plan: floor, 1 m grid, bounds,
/// obstacles (mesh triangles projected on the floor), the trails and footprints of the plan,
/// the box at goal (ghost) and at start, and the regrasp points. Line widths follow the
/// camera's scale. Fails only when a mesh cannot be read.
Status buildTopView(const Scene& scene, const Plan* plan, const TopCamera& camera,
                    TriangleList& out);

}  // namespace pivot::render
