#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "collision/Footprint.h"
#include "collision/RectDistance.h"

namespace pivot {

/// One straight piece of a footprint's outline (or of one of its open lines), tagged with the
/// footprint it belongs to.
struct FootprintEdge {
  Point2 a, b;
  int footprint = 0;
  bool bounding = true;  ///< bounds an area (false: an open line with no area on either side)
};

/// The nearest edge to a query, and how far it is.
struct NearestEdge {
  int edge = -1;  ///< index in edges(); -1 when there are none
  double distance = std::numeric_limits<double>::infinity();
};

/// Exact planar queries of rectangles and points against a set of footprints: every edge of
/// them in a bounding-volume hierarchy, and a grid that tells, for most of the floor, whether a
/// point lies inside an area without casting a ray. Immutable once built; queries are const and
/// allocate nothing on the common paths.
class FootprintIndex {
 public:
  FootprintIndex() = default;
  explicit FootprintIndex(const std::vector<Footprint>& footprints);

  /// True when the rectangle touches or overlaps any footprint.
  bool overlaps(const FloorRect& r) const;
  /// Exact distance from the rectangle to the nearest footprint; 0 when it touches one. Values
  /// at or above `atMost` are only lower bounds (the search stops there).
  double distance(const FloorRect& r,
                  double atMost = std::numeric_limits<double>::infinity()) const;
  /// The footprints the rectangle touches or overlaps, ascending.
  std::vector<int> touching(const FloorRect& r) const;
  /// The footprint nearest to the rectangle (-1 when there are none), and its distance.
  std::pair<int, double> nearestFootprint(const FloorRect& r) const;

  /// The edge nearest to a point.
  NearestEdge nearestEdge(double x, double y) const;
  /// True when the point lies inside an area of some footprint (edges count as inside).
  bool inside(double x, double y) const;

  /// Indices of the edges whose bounding boxes come within `margin` of the box [lo, hi].
  void edgesNear(const Point2& lo, const Point2& hi, double margin, std::vector<int>& out) const;
  /// True when the segment pq touches an edge or lies in an area.
  bool segmentBlocked(const Point2& p, const Point2& q) const;

  const std::vector<FootprintEdge>& edges() const { return edges_; }

 private:
  struct Node {
    double minX, minY, maxX, maxY;
    int left = -1, right = -1;  ///< inner node's children; leaf: -1
    int first = 0, count = 0;   ///< leaf: edges order_[first, first + count)
  };
  enum class Cell : std::uint8_t { Outside, Inside, Mixed };

  int build(int first, int count);
  /// Depth-first over the nodes that `keep` accepts, calling `visit` on their edges' indices
  /// until it returns true (then true).
  template <class Keep, class Visit>
  bool walk(const Keep& keep, const Visit& visit) const;
  /// Best first: the nodes whose `gap` (a lower bound of what their edges can give) `keep`
  /// accepts, the nearer child first, calling `visit` on their edges until it returns true.
  template <class Gap, class Keep, class Visit>
  void nearestFirst(const Gap& gap, const Keep& keep, const Visit& visit) const;
  void buildCells();
  /// Footprints with the point inside one of their areas (ray crossings), ascending.
  void containing(double x, double y, std::vector<int>& out) const;
  bool insideByRay(double x, double y) const;
  /// The footprint of an edge that meets the rectangle, or -1. With `all`, goes on through every
  /// such edge, adding its footprint there.
  int meets(const FloorRect& r, std::vector<int>* all) const;

  std::vector<FootprintEdge> edges_;
  std::vector<int> order_;  ///< edge indices, grouped by leaf
  std::vector<Node> nodes_;
  // Grid over the edges' bounding box: cells that no bounding edge crosses are wholly inside
  // or wholly outside the areas.
  double cellSize_ = 1.0, gridX_ = 0.0, gridY_ = 0.0;
  int cellsX_ = 0, cellsY_ = 0;
  std::vector<Cell> cells_;
};

}  // namespace pivot
