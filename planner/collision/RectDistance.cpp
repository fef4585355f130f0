#include "collision/RectDistance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pivot {

FloorRect FloorRect::make(const Pose2& pose, double sx, double sy) {
  FloorRect r;
  r.pose = pose;
  r.hx = sx / 2.0;
  r.hy = sy / 2.0;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  r.c = c;
  r.s = s;
  const double u[4] = {r.hx, -r.hx, -r.hx, r.hx};
  const double v[4] = {r.hy, r.hy, -r.hy, -r.hy};
  r.minX = r.minY = std::numeric_limits<double>::infinity();
  r.maxX = r.maxY = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const double x = pose.x + c * u[i] - s * v[i];
    const double y = pose.y + s * u[i] + c * v[i];
    r.corners[2 * i] = x;
    r.corners[2 * i + 1] = y;
    r.minX = std::min(r.minX, x);
    r.maxX = std::max(r.maxX, x);
    r.minY = std::min(r.minY, y);
    r.maxY = std::max(r.maxY, y);
  }
  return r;
}

namespace {

// Whether b's corners all lie beyond one of a's axes (a separating axis of a).
bool separatedByAxesOf(const FloorRect& a, const FloorRect& b) {
  const double c = a.c, s = a.s;
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  for (int i = 0; i < 4; ++i) {
    const double dx = b.corners[2 * i] - a.pose.x, dy = b.corners[2 * i + 1] - a.pose.y;
    const double u = c * dx + s * dy, v = -s * dx + c * dy;
    lo[0] = std::min(lo[0], u);
    hi[0] = std::max(hi[0], u);
    lo[1] = std::min(lo[1], v);
    hi[1] = std::max(hi[1], v);
  }
  return lo[0] > a.hx || hi[0] < -a.hx || lo[1] > a.hy || hi[1] < -a.hy;
}

// Over every corner of one rectangle and every side of the other: for disjoint convex polygons
// the closest pair has a corner of one of them. Returns the squared distance.
double closestCornerPair(const FloorRect& a, const FloorRect& b, std::array<double, 2>& pa,
                         std::array<double, 2>& pb) {
  double best = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2; ++pass) {
    const FloorRect& p = pass == 0 ? a : b;
    const FloorRect& q = pass == 0 ? b : a;
    for (int i = 0; i < 4; ++i) {
      const double px = p.corners[2 * i], py = p.corners[2 * i + 1];
      for (int j = 0; j < 4; ++j) {
        const int k = (j + 1) % 4;
        const double ax = q.corners[2 * j], ay = q.corners[2 * j + 1];
        const double ex = q.corners[2 * k] - ax, ey = q.corners[2 * k + 1] - ay;
        const double len = ex * ex + ey * ey;
        const double t =
            len > 0.0 ? std::clamp(((px - ax) * ex + (py - ay) * ey) / len, 0.0, 1.0) : 0.0;
        const double cx = ax + t * ex, cy = ay + t * ey;
        const double d = (cx - px) * (cx - px) + (cy - py) * (cy - py);
        if (d < best) {
          best = d;
          pa = pass == 0 ? std::array<double, 2>{px, py} : std::array<double, 2>{cx, cy};
          pb = pass == 0 ? std::array<double, 2>{cx, cy} : std::array<double, 2>{px, py};
        }
      }
    }
  }
  return best;
}

}  // namespace

double pointRectDistance(double x, double y, const Pose2& centre, double hx, double hy) {
  const Pose2 local = relative(centre, {x, y, 0.0});
  return std::hypot(std::max(std::abs(local.x) - hx, 0.0), std::max(std::abs(local.y) - hy, 0.0));
}

bool rectsOverlap(const FloorRect& a, const FloorRect& b) {
  return !separatedByAxesOf(a, b) && !separatedByAxesOf(b, a);
}

double rectDistance(const FloorRect& a, const FloorRect& b) {
  if (rectsOverlap(a, b)) return 0.0;
  std::array<double, 2> pa{}, pb{};
  return std::sqrt(closestCornerPair(a, b, pa, pb));
}

}  // namespace pivot
