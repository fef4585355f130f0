#include "collision/FootprintIndex.h"

#include <algorithm>
#include <cmath>

namespace pivot {

namespace {

// Deep enough for any hierarchy of median splits over fewer than 2^60 edges.
constexpr int kStackSize = 128;
constexpr int kLeafSize = 4;
// The inside grid: cells no smaller than this (m), and no more cells than kMaxCells.
constexpr double kMinCell = 0.1;
constexpr double kMaxCells = 4.0e6;

// A point in the rectangle's own frame (centred, along its sides).
Point2 local(const FloorRect& r, const Point2& p) {
  const double dx = p[0] - r.pose.x, dy = p[1] - r.pose.y;
  return {r.c * dx + r.s * dy, -r.s * dx + r.c * dy};
}

// Liang-Barsky: whether the segment ab meets the closed box [-hx, hx] x [-hy, hy].
bool segmentMeetsBox(const Point2& a, const Point2& b, double hx, double hy) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a[0] + hx, hx - a[0], a[1] + hy, hy - a[1]};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
  }
  return true;
}

double pointBoxSquared(const Point2& p, double hx, double hy) {
  const double dx = std::max(std::abs(p[0]) - hx, 0.0);
  const double dy = std::max(std::abs(p[1]) - hy, 0.0);
  return dx * dx + dy * dy;
}

double pointSegmentSquared(double px, double py, const Point2& a, const Point2& b) {
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double len = ex * ex + ey * ey;
  const double t =
      len > 0.0 ? std::clamp(((px - a[0]) * ex + (py - a[1]) * ey) / len, 0.0, 1.0) : 0.0;
  const double cx = a[0] + t * ex - px, cy = a[1] + t * ey - py;
  return cx * cx + cy * cy;
}

// Exact squared distance from the segment ab (in the rectangle's frame) to the rectangle: for
// disjoint convex sets the nearest pair has an end point or a corner in it.
double segmentBoxSquared(const Point2& a, const Point2& b, double hx, double hy) {
  if (segmentMeetsBox(a, b, hx, hy)) return 0.0;
  double best = std::min(pointBoxSquared(a, hx, hy), pointBoxSquared(b, hx, hy));
  for (const double cx : {hx, -hx})
    for (const double cy : {hy, -hy}) best = std::min(best, pointSegmentSquared(cx, cy, a, b));
  return best;
}

double segmentBoxDistance(const Point2& a, const Point2& b, double hx, double hy) {
  return std::sqrt(segmentBoxSquared(a, b, hx, hy));
}

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool onSegment(const Point2& a, const Point2& b, const Point2& p) {
  return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) &&
         std::min(a[1], b[1]) <= p[1] && p[1] <= std::max(a[1], b[1]);
}

// Closed segments ab and cd meet.
bool segmentsMeet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b);
  const double d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return (d1 == 0 && onSegment(c, d, a)) || (d2 == 0 && onSegment(c, d, b)) ||
         (d3 == 0 && onSegment(a, b, c)) || (d4 == 0 && onSegment(a, b, d));
}

double boxGap(double aminX, double aminY, double amaxX, double amaxY, double bminX, double bminY,
              double bmaxX, double bmaxY) {
  const double gx = std::max({bminX - amaxX, aminX - bmaxX, 0.0});
  const double gy = std::max({bminY - amaxY, aminY - bmaxY, 0.0});
  return std::sqrt(gx * gx + gy * gy);
}

}  // namespace

FootprintIndex::FootprintIndex(const std::vector<Footprint>& footprints) {
  const auto ring = [&](const std::vector<Point2>& points, int f, bool closed, bool bounding) {
    const std::size_t n = points.size();
    if (n < 2) return;
    for (std::size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) {
      const Point2& a = points[i];
      const Point2& b = points[(i + 1) % n];
      if (a != b) edges_.push_back({a, b, f, bounding});
    }
  };
  for (std::size_t f = 0; f < footprints.size(); ++f) {
    const int id = static_cast<int>(f);
    for (const FootprintPolygon& p : footprints[f].polygons) {
      ring(p.outer, id, true, true);
      for (const auto& hole : p.holes) ring(hole, id, true, true);
    }
    for (const auto& line : footprints[f].lines) ring(line, id, false, false);
  }
  order_.resize(edges_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
  if (!edges_.empty()) build(0, static_cast<int>(edges_.size()));
  buildCells();
}

int FootprintIndex::build(int first, int count) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  Node node;
  node.minX = node.minY = std::numeric_limits<double>::infinity();
  node.maxX = node.maxY = -std::numeric_limits<double>::infinity();
  double cminX = node.minX, cminY = node.minY, cmaxX = node.maxX, cmaxY = node.maxY;
  for (int i = first; i < first + count; ++i) {
    const FootprintEdge& e = edges_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])];
    node.minX = std::min({node.minX, e.a[0], e.b[0]});
    node.maxX = std::max({node.maxX, e.a[0], e.b[0]});
    node.minY = std::min({node.minY, e.a[1], e.b[1]});
    node.maxY = std::max({node.maxY, e.a[1], e.b[1]});
    const double cx = (e.a[0] + e.b[0]) / 2.0, cy = (e.a[1] + e.b[1]) / 2.0;
    cminX = std::min(cminX, cx);
    cmaxX = std::max(cmaxX, cx);
    cminY = std::min(cminY, cy);
    cmaxY = std::max(cmaxY, cy);
  }
  if (count <= kLeafSize) {
    node.first = first;
    node.count = count;
    nodes_[static_cast<std::size_t>(id)] = node;
    return id;
  }
  // Median split across the longer side of the edges' centres; ties by index, so the
  // hierarchy (and so every answer) does not depend on the sort's order.
  const int axis = (cmaxX - cminX) >= (cmaxY - cminY) ? 0 : 1;
  const auto centre = [&](int e) {
    const FootprintEdge& x = edges_[static_cast<std::size_t>(e)];
    return x.a[static_cast<std::size_t>(axis)] + x.b[static_cast<std::size_t>(axis)];
  };
  const auto begin = order_.begin() + first;
  std::nth_element(begin, begin + count / 2, begin + count, [&](int l, int r) {
    const double cl = centre(l), cr = centre(r);
    return cl < cr || (cl == cr && l < r);
  });
  node.left = build(first, count / 2);
  node.right = build(first + count / 2, count - count / 2);
  nodes_[static_cast<std::size_t>(id)] = node;
  return id;
}

template <class Keep, class Visit>
bool FootprintIndex::walk(const Keep& keep, const Visit& visit) const {
  if (nodes_.empty()) return false;
  int stack[kStackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[static_cast<std::size_t>(stack[--top])];
    if (!keep(n)) continue;
    if (n.left >= 0) {
      stack[top++] = n.left;
      stack[top++] = n.right;
      continue;
    }
    for (int k = n.first; k < n.first + n.count; ++k)
      if (visit(order_[static_cast<std::size_t>(k)])) return true;
  }
  return false;
}

template <class Gap, class Keep, class Visit>
void FootprintIndex::nearestFirst(const Gap& gap, const Keep& keep, const Visit& visit) const {
  if (nodes_.empty()) return;
  int stack[kStackSize];
  int top = 0;
  stack[top++] = 0;
  const auto nodeGap = [&](int i) { return gap(nodes_[static_cast<std::size_t>(i)]); };
  while (top > 0) {
    const int i = stack[--top];
    if (!keep(nodeGap(i))) continue;
    const Node& n = nodes_[static_cast<std::size_t>(i)];
    if (n.left >= 0) {
      // The nearer child on top of the stack: it tightens the bound before the other is seen.
      const bool leftFirst = nodeGap(n.left) <= nodeGap(n.right);
      stack[top++] = leftFirst ? n.right : n.left;
      stack[top++] = leftFirst ? n.left : n.right;
      continue;
    }
    for (int k = n.first; k < n.first + n.count; ++k)
      if (visit(order_[static_cast<std::size_t>(k)])) return;
  }
}

void FootprintIndex::buildCells() {
  cells_.clear();
  cellsX_ = cellsY_ = 0;
  if (nodes_.empty()) return;
  const Node& root = nodes_[0];
  const double w = root.maxX - root.minX, h = root.maxY - root.minY;
  cellSize_ = std::max(kMinCell, std::sqrt(std::max(w * h, 1e-12) / kMaxCells));
  gridX_ = root.minX - cellSize_;
  gridY_ = root.minY - cellSize_;
  cellsX_ = static_cast<int>(std::ceil(w / cellSize_)) + 2;
  cellsY_ = static_cast<int>(std::ceil(h / cellSize_)) + 2;
  cells_.assign(static_cast<std::size_t>(cellsX_) * static_cast<std::size_t>(cellsY_),
                Cell::Outside);
  std::vector<bool> known(cells_.size(), false);
  const auto at = [&](int i, int j) {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(cellsX_) +
           static_cast<std::size_t>(i);
  };
  const auto column = [&](double x) {
    return std::clamp(static_cast<int>(std::floor((x - gridX_) / cellSize_)), 0, cellsX_ - 1);
  };
  const auto row = [&](double y) {
    return std::clamp(static_cast<int>(std::floor((y - gridY_) / cellSize_)), 0, cellsY_ - 1);
  };
  // Every cell a bounding edge passes through (its closed square touched) is mixed: column by
  // column, the stretch of rows the edge spans inside that column. Cells are grown by a little
  // slack so that rounding never lets an edge on a cell's border pass unseen.
  const double slack = 1e-9 * cellSize_;
  for (const FootprintEdge& e : edges_) {
    if (!e.bounding) continue;
    const double x0 = std::min(e.a[0], e.b[0]), x1 = std::max(e.a[0], e.b[0]);
    const int i0 = column(x0), i1 = column(x1);
    for (int i = std::max(0, i0 - 1); i <= std::min(cellsX_ - 1, i1 + 1); ++i) {
      const double cx0 = std::max(x0, gridX_ + i * cellSize_ - slack);
      const double cx1 = std::min(x1, gridX_ + (i + 1) * cellSize_ + slack);
      if (cx0 > cx1) continue;
      const double dx = e.b[0] - e.a[0];
      double ya = e.a[1], yb = e.b[1];
      if (dx != 0.0) {
        ya = e.a[1] + (cx0 - e.a[0]) / dx * (e.b[1] - e.a[1]);
        yb = e.a[1] + (cx1 - e.a[0]) / dx * (e.b[1] - e.a[1]);
      }
      const int j0 = row(std::min(ya, yb)), j1 = row(std::max(ya, yb));
      // One cell more on each side: an edge on a cell's border touches both.
      for (int j = std::max(0, j0 - 1); j <= std::min(cellsY_ - 1, j1 + 1); ++j) {
        const double mx = gridX_ + (i + 0.5) * cellSize_, my = gridY_ + (j + 0.5) * cellSize_;
        const double half = cellSize_ / 2.0 + slack;
        if (segmentMeetsBox({e.a[0] - mx, e.a[1] - my}, {e.b[0] - mx, e.b[1] - my}, half, half)) {
          cells_[at(i, j)] = Cell::Mixed;
          known[at(i, j)] = true;
        }
      }
    }
  }
  // Cells no edge crosses form regions wholly inside or wholly outside: one ray per region.
  std::vector<int> stack;
  for (int j = 0; j < cellsY_; ++j) {
    for (int i = 0; i < cellsX_; ++i) {
      if (known[at(i, j)]) continue;
      const Cell status =
          insideByRay(gridX_ + (i + 0.5) * cellSize_, gridY_ + (j + 0.5) * cellSize_)
              ? Cell::Inside
              : Cell::Outside;
      stack.assign(1, static_cast<int>(at(i, j)));
      known[at(i, j)] = true;
      while (!stack.empty()) {
        const int c = stack.back();
        stack.pop_back();
        cells_[static_cast<std::size_t>(c)] = status;
        const int ci = c % cellsX_, cj = c / cellsX_;
        const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int ni = ci + di[k], nj = cj + dj[k];
          if (ni < 0 || nj < 0 || ni >= cellsX_ || nj >= cellsY_ || known[at(ni, nj)]) continue;
          known[at(ni, nj)] = true;
          stack.push_back(static_cast<int>(at(ni, nj)));
        }
      }
    }
  }
}

void FootprintIndex::containing(double x, double y, std::vector<int>& out) const {
  out.clear();
  // A ray towards +x: an area contains the point when the ray crosses its outline an odd number
  // of times. Edges count when they straddle the ray's line (half-open in y).
  std::vector<int> crossed;
  walk([&](const Node& n) { return y >= n.minY && y <= n.maxY && n.maxX >= x; },
       [&](int id) {
         const FootprintEdge& e = edges_[static_cast<std::size_t>(id)];
         if (!e.bounding || (e.a[1] > y) == (e.b[1] > y)) return false;
         const double xi = e.a[0] + (y - e.a[1]) / (e.b[1] - e.a[1]) * (e.b[0] - e.a[0]);
         if (xi > x) crossed.push_back(e.footprint);
         return false;
       });
  std::sort(crossed.begin(), crossed.end());
  for (std::size_t i = 0; i < crossed.size();) {
    std::size_t j = i;
    while (j < crossed.size() && crossed[j] == crossed[i]) ++j;
    if ((j - i) % 2 == 1) out.push_back(crossed[i]);
    i = j;
  }
}

bool FootprintIndex::insideByRay(double x, double y) const {
  std::vector<int> found;
  containing(x, y, found);
  return !found.empty();
}

bool FootprintIndex::inside(double x, double y) const {
  if (cells_.empty()) return false;
  const double fi = std::floor((x - gridX_) / cellSize_), fj = std::floor((y - gridY_) / cellSize_);
  if (fi < 0 || fj < 0 || fi >= cellsX_ || fj >= cellsY_) return insideByRay(x, y);
  const Cell c = cells_[static_cast<std::size_t>(fj) * static_cast<std::size_t>(cellsX_) +
                        static_cast<std::size_t>(fi)];
  if (c == Cell::Mixed) return insideByRay(x, y);
  return c == Cell::Inside;
}

namespace {

bool boxesOverlap(double aminX, double aminY, double amaxX, double amaxY, double bminX,
                  double bminY, double bmaxX, double bmaxY) {
  return !(amaxX < bminX || bmaxX < aminX || amaxY < bminY || bmaxY < aminY);
}

}  // namespace

int FootprintIndex::meets(const FloorRect& r, std::vector<int>* all) const {
  int first = -1;
  walk(
      [&](const Node& n) {
        return boxesOverlap(n.minX, n.minY, n.maxX, n.maxY, r.minX, r.minY, r.maxX, r.maxY);
      },
      [&](int id) {
        const FootprintEdge& e = edges_[static_cast<std::size_t>(id)];
        if (!boxesOverlap(std::min(e.a[0], e.b[0]), std::min(e.a[1], e.b[1]),
                          std::max(e.a[0], e.b[0]), std::max(e.a[1], e.b[1]), r.minX, r.minY,
                          r.maxX, r.maxY) ||
            !segmentMeetsBox(local(r, e.a), local(r, e.b), r.hx, r.hy))
          return false;
        if (first < 0) first = e.footprint;
        if (all) all->push_back(e.footprint);
        return all == nullptr;
      });
  return first;
}

bool FootprintIndex::overlaps(const FloorRect& r) const {
  if (meets(r, nullptr) >= 0) return true;
  // No edge meets the rectangle: it lies wholly inside an area or wholly outside all of them.
  return inside(r.pose.x, r.pose.y);
}

double FootprintIndex::distance(const FloorRect& r, double atMost) const {
  if (nodes_.empty()) return atMost;
  const auto gapSq = [&](double minX, double minY, double maxX, double maxY) {
    const double gx = std::max({minX - r.maxX, r.minX - maxX, 0.0});
    const double gy = std::max({minY - r.maxY, r.minY - maxY, 0.0});
    return gx * gx + gy * gy;
  };
  double bestSq = atMost * atMost;
  nearestFirst([&](const Node& n) { return gapSq(n.minX, n.minY, n.maxX, n.maxY); },
               [&](double gap) { return gap < bestSq; },
               [&](int id) {
                 const FootprintEdge& e = edges_[static_cast<std::size_t>(id)];
                 if (gapSq(std::min(e.a[0], e.b[0]), std::min(e.a[1], e.b[1]),
                           std::max(e.a[0], e.b[0]), std::max(e.a[1], e.b[1])) >= bestSq)
                   return false;
                 bestSq =
                     std::min(bestSq, segmentBoxSquared(local(r, e.a), local(r, e.b), r.hx, r.hy));
                 return bestSq <= 0.0;
               });
  if (bestSq <= 0.0 || inside(r.pose.x, r.pose.y)) return 0.0;
  return bestSq < atMost * atMost ? std::sqrt(bestSq) : atMost;
}

std::vector<int> FootprintIndex::touching(const FloorRect& r) const {
  std::vector<int> out;
  meets(r, &out);
  std::vector<int> inside;
  containing(r.pose.x, r.pose.y, inside);
  out.insert(out.end(), inside.begin(), inside.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::pair<int, double> FootprintIndex::nearestFootprint(const FloorRect& r) const {
  std::vector<int> inside;
  containing(r.pose.x, r.pose.y, inside);
  if (!inside.empty()) return {inside.front(), 0.0};
  std::pair<int, double> best{-1, std::numeric_limits<double>::infinity()};
  walk(
      [&](const Node& n) {
        return boxGap(r.minX, r.minY, r.maxX, r.maxY, n.minX, n.minY, n.maxX, n.maxY) < best.second;
      },
      [&](int id) {
        const FootprintEdge& e = edges_[static_cast<std::size_t>(id)];
        const double d = segmentBoxDistance(local(r, e.a), local(r, e.b), r.hx, r.hy);
        if (d < best.second || (d == best.second && e.footprint < best.first))
          best = {e.footprint, d};
        return false;
      });
  return best;
}

NearestEdge FootprintIndex::nearestEdge(double x, double y) const {
  NearestEdge best;
  double bestSq = std::numeric_limits<double>::infinity();
  nearestFirst(
      [&](const Node& n) {
        const double gx = std::max({n.minX - x, x - n.maxX, 0.0});
        const double gy = std::max({n.minY - y, y - n.maxY, 0.0});
        return gx * gx + gy * gy;
      },
      [&](double gap) { return gap <= bestSq; },  // ties too: they may have a lower index
      [&](int id) {
        const FootprintEdge& e = edges_[static_cast<std::size_t>(id)];
        const double d = pointSegmentSquared(x, y, e.a, e.b);
        // Ties go to the lower index, so the answer does not depend on the hierarchy.
        if (d < bestSq || (d == bestSq && id < best.edge)) {
          bestSq = d;
          best.edge = id;
        }
        return false;
      });
  best.distance = std::sqrt(bestSq);
  return best;
}

void FootprintIndex::edgesNear(const Point2& lo, const Point2& hi, double margin,
                               std::vector<int>& out) const {
  out.clear();
  const double minX = lo[0] - margin, minY = lo[1] - margin;
  const double maxX = hi[0] + margin, maxY = hi[1] + margin;
  walk(
      [&](const Node& n) {
        return boxesOverlap(n.minX, n.minY, n.maxX, n.maxY, minX, minY, maxX, maxY);
      },
      [&](int id) {
        const FootprintEdge& e = edges_[static_cast<std::size_t>(id)];
        if (boxesOverlap(std::min(e.a[0], e.b[0]), std::min(e.a[1], e.b[1]),
                         std::max(e.a[0], e.b[0]), std::max(e.a[1], e.b[1]), minX, minY, maxX,
                         maxY))
          out.push_back(id);
        return false;
      });
  std::sort(out.begin(), out.end());
}

bool FootprintIndex::segmentBlocked(const Point2& p, const Point2& q) const {
  std::vector<int> near;
  edgesNear({std::min(p[0], q[0]), std::min(p[1], q[1])},
            {std::max(p[0], q[0]), std::max(p[1], q[1])}, 0.0, near);
  for (int id : near) {
    const FootprintEdge& e = edges_[static_cast<std::size_t>(id)];
    if (segmentsMeet(p, q, e.a, e.b)) return true;
  }
  return inside((p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0);
}

}  // namespace pivot
