#include "collision/Footprint.h"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "collision/FootprintIndex.h"

namespace pivot {

namespace {

using ClipperLib::cInt;
using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;

// Clipper works in integers: one unit is a micrometre, so a room of ±1 km stays within the
// range where it needs no 128-bit arithmetic.
constexpr double kUnit = 1e-6;
// An open piece this close (in units) to an area's outline lies on it: the area holds it.
constexpr double kOnOutlineUnits = 2.0;
// A projected triangle narrower than this (in units) has no area: it is a segment.
constexpr double kThinUnits = 1.0;

cInt units(double v) {
  return static_cast<cInt>(std::llround(v / kUnit));
}
Point2 metres(const IntPoint& p) {
  return {static_cast<double>(p.X) * kUnit, static_cast<double>(p.Y) * kUnit};
}

struct Vertex3 {
  double x, y, z;
};

// Keeps the part of a convex polygon where sign * (z - height) >= 0 (Sutherland-Hodgman).
void clipAtHeight(std::vector<Vertex3>& poly, double height, double sign) {
  std::vector<Vertex3> out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vertex3& a = poly[i];
    const Vertex3& b = poly[(i + 1) % n];
    const double da = sign * (a.z - height), db = sign * (b.z - height);
    if (da >= 0.0) out.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) {
      const double t = da / (da - db);
      out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), height});
    }
  }
  poly = std::move(out);
}

__int128 doubledArea(const Path& p) {
  __int128 sum = 0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    const IntPoint& a = p[i];
    const IntPoint& b = p[(i + 1) % n];
    sum += static_cast<__int128>(a.X) * b.Y - static_cast<__int128>(b.X) * a.Y;
  }
  return sum;
}

// The two points of a polygon farthest apart: a sliver's ends.
std::pair<IntPoint, IntPoint> farthestPair(const Path& p) {
  std::pair<IntPoint, IntPoint> ends{p[0], p[0]};
  double longest = -1.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double d =
          std::hypot(static_cast<double>(p[i].X - p[j].X), static_cast<double>(p[i].Y - p[j].Y));
      if (d > longest) {
        longest = d;
        ends = {p[i], p[j]};
      }
    }
  return ends;
}

// A polygon whose area is less than `units` times its chord between `ends` is a sliver seen
// edge-on (an upright face, or one rounded off its line): it covers no floor worth having.
bool thinnerThan(__int128 area, const std::pair<IntPoint, IntPoint>& ends, double units) {
  const double chord = std::hypot(static_cast<double>(ends.first.X - ends.second.X),
                                  static_cast<double>(ends.first.Y - ends.second.Y));
  const double a = static_cast<double>(area < 0 ? -area : area) / 2.0;
  return a <= units * chord;
}

bool lexLess(const IntPoint& a, const IntPoint& b) {
  return a.X < b.X || (a.X == b.X && a.Y < b.Y);
}

std::uint64_t edgeKey(int i, int j) {
  const auto lo = static_cast<std::uint64_t>(std::min(i, j));
  const auto hi = static_cast<std::uint64_t>(std::max(i, j));
  return (lo << 32) | hi;
}

// Which triangles belong to a closed part of the mesh: a set of triangles joined through shared
// edges, each of whose edges is shared by exactly two of them, so that it bounds a solid (a
// solid that touches another part at a vertex stays closed). Triangles that repeat a vertex
// have no area and no say.
std::vector<bool> closedParts(const TriangleMesh& mesh) {
  const std::size_t n = mesh.triangles.size();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      int& p = parent[static_cast<std::size_t>(i)];
      p = parent[static_cast<std::size_t>(p)];
      i = p;
    }
    return i;
  };
  const auto proper = [](const std::array<int, 3>& t) {
    return t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
  };
  std::vector<std::pair<std::uint64_t, int>> edges;  // edge, triangle
  edges.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& t = mesh.triangles[i];
    if (!proper(t)) continue;
    for (int k = 0; k < 3; ++k)
      edges.push_back({edgeKey(t[k], t[(k + 1) % 3]), static_cast<int>(i)});
  }
  std::sort(edges.begin(), edges.end());
  std::vector<int> badEdge;  // a triangle of each edge not shared by exactly two
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    for (; j < edges.size() && edges[j].first == edges[i].first; ++j)
      parent[static_cast<std::size_t>(root(edges[j].second))] = root(edges[i].second);
    if (j - i != 2) badEdge.push_back(edges[i].second);
    i = j;
  }
  std::vector<bool> open(n, false);
  for (const int t : badEdge) open[static_cast<std::size_t>(root(t))] = true;
  std::vector<bool> closed(n, false);
  for (std::size_t i = 0; i < n; ++i)
    closed[i] =
        proper(mesh.triangles[i]) && !open[static_cast<std::size_t>(root(static_cast<int>(i)))];
  return closed;
}

// The loops where the plane z = height cuts the mesh's closed parts: each triangle that crosses it
// gives a segment between the two edges it crosses, and segments chain through shared mesh edges.
// Chains that do not close (an edge shared by three triangles) are dropped: the triangles' own
// projections already hold their geometry. Each loop runs with the solid on its
// left as most of its triangles' normals say (outlines counter-clockwise, holes clockwise), so
// that loops of overlapping parts add up instead of cancelling.
Paths crossSection(const std::vector<Vertex3>& v, const std::vector<std::array<int, 3>>& tris,
                   const std::vector<bool>& closed, double height) {
  struct Cut {
    std::uint64_t key[2];
    IntPoint point[2];
    double inward[2];  // the triangle's normal turned a quarter: the way the loop should run
  };
  std::vector<Cut> cuts;
  for (std::size_t ti = 0; ti < tris.size(); ++ti) {
    if (!closed[ti]) continue;
    const auto& t = tris[ti];
    bool above[3];
    for (int k = 0; k < 3; ++k) above[k] = v[static_cast<std::size_t>(t[k])].z > height;
    if (above[0] == above[1] && above[1] == above[2]) continue;
    Cut cut{};
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const int i = t[k], j = t[(k + 1) % 3];
      if (above[k] == above[(k + 1) % 3]) continue;
      const Vertex3& a = v[static_cast<std::size_t>(i)];
      const Vertex3& b = v[static_cast<std::size_t>(j)];
      const double s = (height - a.z) / (b.z - a.z);
      cut.key[n] = edgeKey(i, j);
      cut.point[n] = {units(a.x + s * (b.x - a.x)), units(a.y + s * (b.y - a.y))};
      ++n;
    }
    if (n != 2 || cut.key[0] == cut.key[1]) continue;
    const Vertex3& a = v[static_cast<std::size_t>(t[0])];
    const Vertex3& b = v[static_cast<std::size_t>(t[1])];
    const Vertex3& c = v[static_cast<std::size_t>(t[2])];
    const double nx = (b.y - a.y) * (c.z - a.z) - (b.z - a.z) * (c.y - a.y);
    const double ny = (b.z - a.z) * (c.x - a.x) - (b.x - a.x) * (c.z - a.z);
    cut.inward[0] = -ny;
    cut.inward[1] = nx;
    cuts.push_back(cut);
  }
  // Each mesh edge joins at most two cuts on a closed, manifold mesh.
  std::unordered_map<std::uint64_t, std::array<int, 2>> at;
  std::unordered_set<std::uint64_t> crowded;  // edges that join three cuts or more
  for (std::size_t c = 0; c < cuts.size(); ++c) {
    for (const std::uint64_t key : cuts[c].key) {
      auto [it, fresh] = at.try_emplace(key, std::array<int, 2>{-1, -1});
      if (fresh || it->second[1] == -1) {
        it->second[fresh ? 0 : 1] = static_cast<int>(c);
      } else {
        crowded.insert(key);
      }
    }
  }
  const auto vote = [](const Cut& c, const IntPoint& from, const IntPoint& to) {
    const double along = static_cast<double>(to.X - from.X) * c.inward[0] +
                         static_cast<double>(to.Y - from.Y) * c.inward[1];
    return along > 0.0 ? 1 : (along < 0.0 ? -1 : 0);
  };
  Paths loops;
  std::vector<bool> used(cuts.size(), false);
  for (std::size_t c0 = 0; c0 < cuts.size(); ++c0) {
    if (used[c0]) continue;
    used[c0] = true;
    const std::uint64_t start = cuts[c0].key[0];
    std::uint64_t key = cuts[c0].key[1];
    Path loop{cuts[c0].point[0], cuts[c0].point[1]};
    int votes = vote(cuts[c0], cuts[c0].point[0], cuts[c0].point[1]);
    int current = static_cast<int>(c0);
    bool closed = false;
    for (;;) {
      if (key == start) {
        closed = true;
        loop.pop_back();  // the first point again
        break;
      }
      if (crowded.count(key)) break;
      const std::array<int, 2>& ends = at[key];
      const int next = ends[0] == current ? ends[1] : ends[0];
      if (next < 0 || used[static_cast<std::size_t>(next)]) break;
      used[static_cast<std::size_t>(next)] = true;
      const Cut& n = cuts[static_cast<std::size_t>(next)];
      const int side = n.key[0] == key ? 1 : 0;  // the end not at `key`
      votes += vote(n, n.point[1 - side], n.point[side]);
      key = n.key[side];
      loop.push_back(n.point[side]);
      current = next;
    }
    if (!closed || loop.size() < 3) continue;
    if (votes < 0) std::reverse(loop.begin(), loop.end());
    loops.push_back(std::move(loop));
  }
  return loops;
}

// Collinear segments that overlap or touch, merged: many upright triangles of one sheet project
// onto the same line.
std::vector<std::pair<IntPoint, IntPoint>> mergeCollinear(
    std::vector<std::pair<IntPoint, IntPoint>> segments) {
  struct OnLine {
    cInt dx, dy;      // the line's direction, reduced (first non-zero component positive)
    __int128 offset;  // dx * y - dy * x, the same for every point of the line
    __int128 t0, t1;  // the segment's stretch along the line
    IntPoint a, b;
  };
  std::vector<OnLine> on;
  on.reserve(segments.size());
  for (auto& [a, b] : segments) {
    if (lexLess(b, a)) std::swap(a, b);
    cInt dx = b.X - a.X, dy = b.Y - a.Y;
    const cInt g = std::gcd(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy);
    dx /= g;
    dy /= g;
    const auto along = [&](const IntPoint& p) {
      return static_cast<__int128>(dx) * p.X + static_cast<__int128>(dy) * p.Y;
    };
    on.push_back({dx, dy, static_cast<__int128>(dx) * a.Y - static_cast<__int128>(dy) * a.X,
                  along(a), along(b), a, b});
  }
  std::sort(on.begin(), on.end(), [](const OnLine& l, const OnLine& r) {
    if (l.dx != r.dx) return l.dx < r.dx;
    if (l.dy != r.dy) return l.dy < r.dy;
    if (l.offset != r.offset) return l.offset < r.offset;
    return l.t0 < r.t0;
  });
  std::vector<std::pair<IntPoint, IntPoint>> merged;
  for (std::size_t i = 0; i < on.size();) {
    OnLine run = on[i];
    std::size_t j = i + 1;
    while (j < on.size() && on[j].dx == run.dx && on[j].dy == run.dy &&
           on[j].offset == run.offset && on[j].t0 <= run.t1) {
      if (on[j].t1 > run.t1) {
        run.t1 = on[j].t1;
        run.b = on[j].b;
      }
      ++j;
    }
    merged.push_back({run.a, run.b});
    i = j;
  }
  return merged;
}

// A ring starting at its lowest vertex (by x, then y): the same outline gives the same edges in
// the same order, however it was made.
std::vector<Point2> canonicalRing(const Path& path) {
  std::vector<Point2> ring;
  if (path.empty()) return ring;
  const auto first = std::min_element(path.begin(), path.end(), lexLess);
  for (auto it = first; it != path.end(); ++it) ring.push_back(metres(*it));
  for (auto it = path.begin(); it != first; ++it) ring.push_back(metres(*it));
  return ring;
}

FootprintPolygon polygonOf(const ClipperLib::PolyNode& outer) {
  FootprintPolygon p;
  p.outer = canonicalRing(outer.Contour);
  for (const ClipperLib::PolyNode* hole : outer.Childs)
    p.holes.push_back(canonicalRing(hole->Contour));
  return p;
}

// Outer outlines with their holes; islands inside holes are outer outlines again.
void collectPolygons(const ClipperLib::PolyNode& node, std::vector<FootprintPolygon>& out) {
  for (const ClipperLib::PolyNode* child : node.Childs) {
    if (child->IsHole()) {
      collectPolygons(*child, out);
      continue;
    }
    out.push_back(polygonOf(*child));
    for (const ClipperLib::PolyNode* hole : child->Childs) collectPolygons(*hole, out);
  }
}

}  // namespace

HeightBand planningBand(const Scene& scene) {
  return {kFloorTolerance, std::max(scene.robot.height, scene.object_sz)};
}

std::size_t Footprint::vertexCount() const {
  std::size_t n = 0;
  for (const FootprintPolygon& p : polygons) {
    n += p.outer.size();
    for (const auto& h : p.holes) n += h.size();
  }
  for (const auto& l : lines) n += l.size();
  return n;
}

Footprint rectangleFootprint(const Pose2& centre, double sx, double sy) {
  const FloorRect r = FloorRect::make(centre, sx, sy);
  Path corners;
  for (int i = 0; i < 4; ++i)
    corners.push_back({units(r.corners[2 * i]), units(r.corners[2 * i + 1])});
  Footprint f;
  f.polygons.push_back({canonicalRing(corners), {}});
  return f;
}

Footprint boxFootprint(const BoxObstacle& box, const HeightBand& band) {
  if (box.height <= band.floor) return {};
  return rectangleFootprint({box.cx, box.cy, box.yaw}, box.sx, box.sy);
}

Footprint meshFootprint(const TriangleMesh& mesh, const Pose2& pose, double scale,
                        const HeightBand& band) {
  Footprint fp;
  fp.triangles = mesh.triangles.size();
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  std::vector<Vertex3> v;
  v.reserve(mesh.vertices.size());
  for (const auto& p : mesh.vertices) {
    const double x = scale * p[0], y = scale * p[1];
    v.push_back({pose.x + c * x - s * y, pose.y + s * x + c * y, scale * p[2]});
  }

  // Each triangle's part within the band, projected: an area, or (seen edge-on) a segment.
  Paths areas;
  std::vector<std::pair<IntPoint, IntPoint>> segments;
  std::vector<Vertex3> poly;
  for (const auto& t : mesh.triangles) {
    poly = {v[static_cast<std::size_t>(t[0])], v[static_cast<std::size_t>(t[1])],
            v[static_cast<std::size_t>(t[2])]};
    const auto [lo, hi] = std::minmax({poly[0].z, poly[1].z, poly[2].z});
    if (hi <= band.floor) {
      ++fp.floorTriangles;
      continue;
    }
    if (lo > band.top) {
      ++fp.aboveTriangles;
      continue;
    }
    if (lo < band.floor) clipAtHeight(poly, band.floor, 1.0);
    if (hi > band.top) clipAtHeight(poly, band.top, -1.0);
    Path p;
    for (const Vertex3& q : poly) {
      const IntPoint point{units(q.x), units(q.y)};
      if (p.empty() || !(point == p.back())) p.push_back(point);
    }
    while (p.size() > 1 && p.back() == p.front()) p.pop_back();
    if (p.size() < 2) continue;  // a point
    const __int128 area = doubledArea(p);
    const std::pair<IntPoint, IntPoint> ends = farthestPair(p);
    if (thinnerThan(area, ends, kThinUnits)) {
      segments.push_back(ends);
      continue;
    }
    if (area < 0) std::reverse(p.begin(), p.end());
    areas.push_back(std::move(p));
  }
  // A closed solid whose top and bottom lie outside the band still covers its inside: add its
  // cross-sections at the band's floor and top (an outline around a courtyard keeps the
  // courtyard free). Filled on their own first: Clipper's result runs counter-clockwise
  // whichever way the mesh's triangles face.
  const std::vector<bool> closed = closedParts(mesh);
  for (const double height : {band.floor, band.top}) {
    Paths loops = crossSection(v, mesh.triangles, closed, height);
    if (loops.empty()) continue;
    // Where a face's diagonal crosses the plane the loop gets a point on a straight stretch,
    // off it by rounding: such points (within 1.5 µm of the line through their neighbours) go.
    ClipperLib::CleanPolygons(loops, 1.5);
    ClipperLib::Clipper fill;
    fill.AddPaths(loops, ClipperLib::ptSubject, true);
    Paths filled;
    fill.Execute(ClipperLib::ctUnion, filled, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    areas.insert(areas.end(), filled.begin(), filled.end());
  }

  ClipperLib::Clipper join;
  join.AddPaths(areas, ClipperLib::ptSubject, true);
  ClipperLib::PolyTree tree;
  join.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  collectPolygons(tree, fp.polygons);
  if (segments.empty()) return fp;

  // Segments outside every area are upright sheets with no thickness: keep them as lines.
  segments = mergeCollinear(std::move(segments));
  // Each segment split where it meets the areas' outlines; the pieces that lie inside an area
  // or along its outline are held by the area already. (Clipper's open-path clipping would do
  // this, but 6.4 drops some horizontal open paths.)
  Footprint areaOnly;
  areaOnly.polygons = fp.polygons;
  const FootprintIndex outline({areaOnly});
  const double onOutline = kOnOutlineUnits * kUnit;
  const auto held = [&](const Point2& p) {
    return outline.inside(p[0], p[1]) || outline.nearestEdge(p[0], p[1]).distance <= onOutline;
  };
  std::vector<int> near;
  std::vector<double> cuts;
  for (const auto& [ia, ib] : segments) {
    const Point2 a = metres(ia), b = metres(ib);
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    cuts.assign({0.0, 1.0});
    outline.edgesNear({std::min(a[0], b[0]), std::min(a[1], b[1])},
                      {std::max(a[0], b[0]), std::max(a[1], b[1])}, onOutline, near);
    for (const int id : near) {
      const FootprintEdge& e = outline.edges()[static_cast<std::size_t>(id)];
      const double ex = e.b[0] - e.a[0], ey = e.b[1] - e.a[1];
      const double denom = dx * ey - dy * ex;
      const double len2 = dx * dx + dy * dy;
      if (std::abs(denom) <= 1e-12 * std::sqrt(len2 * (ex * ex + ey * ey))) {
        // Parallel: where the edge's ends fall along the segment.
        for (const Point2& q : {e.a, e.b}) {
          const double t = ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / len2;
          if (t > 0.0 && t < 1.0) cuts.push_back(t);
        }
        continue;
      }
      const double t = ((e.a[0] - a[0]) * ey - (e.a[1] - a[1]) * ex) / denom;
      const double u = ((e.a[0] - a[0]) * dy - (e.a[1] - a[1]) * dx) / denom;
      if (t > 0.0 && t < 1.0 && u >= 0.0 && u <= 1.0) cuts.push_back(t);
    }
    std::sort(cuts.begin(), cuts.end());
    std::vector<Point2> line;
    const auto finish = [&] {
      if (line.size() >= 2) fp.lines.push_back(std::move(line));
      line.clear();
    };
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const double t0 = cuts[k], t1 = cuts[k + 1];
      if (t1 <= t0) continue;
      const Point2 p0{a[0] + t0 * dx, a[1] + t0 * dy}, p1{a[0] + t1 * dx, a[1] + t1 * dy};
      const Point2 mid{(p0[0] + p1[0]) / 2.0, (p0[1] + p1[1]) / 2.0};
      if (held(mid)) {
        finish();
        continue;
      }
      if (line.empty()) line.push_back(p0);
      line.push_back(p1);
    }
    finish();
  }
  return fp;
}

}  // namespace pivot
