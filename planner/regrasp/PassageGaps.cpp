#include "regrasp/PassageGaps.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pivot {

namespace {

// The span's ends are pulled in by this much (m) before it is tested for free floor, so that
// the two edges it joins do not count as blocking it.
constexpr double kEndInset = 1e-4;

struct Span {
  Point2 p, q;
  double length = 0.0;
  bool facing = false;  ///< between parallel edges that face each other: the passage's middle
};

// Spans this close in length (m) are as narrow as each other.
constexpr double kSameLength = 1e-7;

Point2 closestOn(const Point2& a, const Point2& b, const Point2& x) {
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double len = ex * ex + ey * ey;
  const double t =
      len > 0.0 ? std::clamp(((x[0] - a[0]) * ex + (x[1] - a[1]) * ey) / len, 0.0, 1.0) : 0.0;
  return {a[0] + t * ex, a[1] + t * ey};
}

double dist(const Point2& a, const Point2& b) {
  return std::hypot(b[0] - a[0], b[1] - a[1]);
}

// The shortest span between two segments that do not cross: an end point of one of them and
// its nearest point on the other. Parallel edges facing each other span from the middle of
// their overlap, the middle of the passage they make.
Span shortestSpan(const FootprintEdge& e, const FootprintEdge& f) {
  Span best;
  best.length = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Point2& p, const Point2& q) {
    const double d = dist(p, q);
    if (d < best.length) best = {p, q, d};
  };
  consider(e.a, closestOn(f.a, f.b, e.a));
  consider(e.b, closestOn(f.a, f.b, e.b));
  consider(closestOn(e.a, e.b, f.a), f.a);
  consider(closestOn(e.a, e.b, f.b), f.b);
  const double ex = e.b[0] - e.a[0], ey = e.b[1] - e.a[1];
  const double fx = f.b[0] - f.a[0], fy = f.b[1] - f.a[1];
  const double le = std::hypot(ex, ey), lf = std::hypot(fx, fy);
  if (le == 0.0 || lf == 0.0 || std::abs(ex * fy - ey * fx) > 1e-9 * le * lf) return best;
  // Parallel: the overlap of f's projection onto e.
  const auto along = [&](const Point2& x) {
    return ((x[0] - e.a[0]) * ex + (x[1] - e.a[1]) * ey) / (le * le);
  };
  const double t0 = std::max(0.0, std::min(along(f.a), along(f.b)));
  const double t1 = std::min(1.0, std::max(along(f.a), along(f.b)));
  if (t0 > t1) return best;
  const double t = (t0 + t1) / 2.0;
  const Point2 p{e.a[0] + t * ex, e.a[1] + t * ey};
  const Point2 q = closestOn(f.a, f.b, p);
  return {p, q, dist(p, q), true};
}

bool shareEnd(const FootprintEdge& e, const FootprintEdge& f) {
  return e.a == f.a || e.a == f.b || e.b == f.a || e.b == f.b;
}

}  // namespace

std::vector<Pose2> passageGaps(const FootprintIndex& index, double narrowest, double widest) {
  const std::vector<FootprintEdge>& edges = index.edges();
  std::vector<Span> spans;
  std::vector<int> near;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const FootprintEdge& e = edges[i];
    index.edgesNear({std::min(e.a[0], e.b[0]), std::min(e.a[1], e.b[1])},
                    {std::max(e.a[0], e.b[0]), std::max(e.a[1], e.b[1])}, widest, near);
    for (const int j : near) {
      if (j <= static_cast<int>(i)) continue;
      const FootprintEdge& f = edges[static_cast<std::size_t>(j)];
      if (shareEnd(e, f)) continue;
      const Span s = shortestSpan(e, f);
      if (s.length <= narrowest || s.length > widest) continue;
      // Free floor all the way across: not through a wall, nor inside an obstacle.
      const double ux = (s.q[0] - s.p[0]) / s.length, uy = (s.q[1] - s.p[1]) / s.length;
      const Point2 p{s.p[0] + kEndInset * ux, s.p[1] + kEndInset * uy};
      const Point2 q{s.q[0] - kEndInset * ux, s.q[1] - kEndInset * uy};
      if (index.segmentBlocked(p, q)) continue;
      spans.push_back(s);
    }
  }
  // Narrowest first; of spans as narrow, those between facing edges (a slot's middle rather
  // than its corner).
  std::stable_sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) {
    if (std::abs(a.length - b.length) > kSameLength) return a.length < b.length;
    return a.facing && !b.facing;
  });
  std::vector<Pose2> gaps;
  for (const Span& s : spans) {
    const Point2 mid{(s.p[0] + s.q[0]) / 2.0, (s.p[1] + s.q[1]) / 2.0};
    const bool known = std::any_of(gaps.begin(), gaps.end(), [&](const Pose2& g) {
      return std::hypot(g.x - mid[0], g.y - mid[1]) < narrowest;
    });
    if (known) continue;
    const double across = std::atan2(s.q[1] - s.p[1], s.q[0] - s.p[0]);
    gaps.push_back({mid[0], mid[1], wrapAngle(across + std::numbers::pi / 2.0)});
  }
  return gaps;
}

}  // namespace pivot
