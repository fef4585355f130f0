#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "collision/MeshLoader.h"
#include "geometry/Pose2.h"
#include "scene/Scene.h"

namespace pivot {

using Point2 = std::array<double, 2>;

/// The heights the planning bodies occupy. Geometry entirely at or below `floor` is floor (a
/// slab under a scanned room, a rug); geometry entirely above `top` passes over every body.
/// Everything between is an obstacle, whatever its height: every planning body stands on the
/// floor and reaches at least the box's top.
struct HeightBand {
  double floor = 0.01;
  double top = 1.54;
};

/// Geometry at or below this height (m) is floor, not obstacle.
inline constexpr double kFloorTolerance = 0.01;

/// From the floor tolerance to the top of the tallest planning body (the robot or the box).
HeightBand planningBand(const Scene& scene);

/// One area of a footprint: a closed outline, counter-clockwise, and the holes in it, clockwise
/// (first point not repeated at the end).
struct FootprintPolygon {
  std::vector<Point2> outer;
  std::vector<std::vector<Point2>> holes;
};

/// An obstacle as the planner sees it: the floor area that its geometry within the height band
/// covers, plus open polylines where that geometry covers no area (an upright sheet of zero
/// thickness), in world coordinates.
struct Footprint {
  std::vector<FootprintPolygon> polygons;
  std::vector<std::vector<Point2>> lines;
  // What the builder saw of the obstacle's triangles, for reports.
  std::size_t triangles = 0;       ///< all of them
  std::size_t floorTriangles = 0;  ///< entirely at or below the band's floor
  std::size_t aboveTriangles = 0;  ///< entirely above the band's top

  bool empty() const { return polygons.empty() && lines.empty(); }
  std::size_t vertexCount() const;
};

/// A rectangle of the floor (centre pose, sizes). Like every footprint, its vertices are rounded
/// to 1 µm and each outline starts at its lowest vertex (by x, then y).
Footprint rectangleFootprint(const Pose2& centre, double sx, double sy);

/// The footprint of a box obstacle: its rectangle, or nothing when it is no taller than the
/// band's floor.
Footprint boxFootprint(const BoxObstacle& box, const HeightBand& band);

/// The footprint of a triangle mesh placed by `pose` (vertices scaled by `scale` first, z up):
/// the union of the floor projections of its triangles clipped to the band, together with the
/// cross-sections of its closed parts at the band's floor and top, so that a solid covers its
/// inside even where only its sides lie within the band (a closed part: connected triangles
/// each of whose edges is shared by exactly two; an open surface, such as walls of zero
/// thickness, covers only what its triangles project onto). Works for meshes of any shape:
/// several components, not convex, not closed, with degenerate triangles.
Footprint meshFootprint(const TriangleMesh& mesh, const Pose2& pose, double scale,
                        const HeightBand& band);

}  // namespace pivot
