#include "DrawList.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pivot::render {
namespace {

Vertex vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n, Rgba c) {
  return {static_cast<float>(p.x()),
          static_cast<float>(p.y()),
          static_cast<float>(p.z()),
          static_cast<float>(n.x()),
          static_cast<float>(n.y()),
          static_cast<float>(n.z()),
          c.r,
          c.g,
          c.b,
          c.a};
}

}  // namespace

void DrawList::clear() {
  triangles.clear();
  lines.clear();
  markers.clear();
}

void DrawList::triangle(double ax, double ay, double bx, double by, double cx, double cy, Rgba c,
                        double z) {
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  triangles.push_back(vertex({ax, ay, z}, none, c));
  triangles.push_back(vertex({bx, by, z}, none, c));
  triangles.push_back(vertex({cx, cy, z}, none, c));
}

void DrawList::rect(const Pose2& pose, double sx, double sy, Rgba c, double z) {
  const double cs = std::cos(pose.yaw), sn = std::sin(pose.yaw);
  double px[4], py[4];
  const double hx[4] = {-sx / 2, sx / 2, sx / 2, -sx / 2},
               hy[4] = {-sy / 2, -sy / 2, sy / 2, sy / 2};
  for (int i = 0; i < 4; ++i) {
    px[i] = pose.x + cs * hx[i] - sn * hy[i];
    py[i] = pose.y + sn * hx[i] + cs * hy[i];
  }
  triangle(px[0], py[0], px[1], py[1], px[2], py[2], c, z);
  triangle(px[0], py[0], px[2], py[2], px[3], py[3], c, z);
}

void DrawList::rectOutline(const Pose2& pose, double sx, double sy, double width, Rgba c,
                           double z) {
  const double w = std::min({width, sx / 2, sy / 2});
  auto band = [&](double dx, double dy, double bx, double by) {
    rect(compose(pose, {dx, dy, 0.0}), bx, by, c, z);
  };
  band(0.0, (sy - w) / 2, sx, w);
  band(0.0, -(sy - w) / 2, sx, w);
  band((sx - w) / 2, 0.0, w, sy - 2 * w);
  band(-(sx - w) / 2, 0.0, w, sy - 2 * w);
}

void DrawList::segment(double ax, double ay, double bx, double by, double width, Rgba c, double z) {
  const double len = std::hypot(bx - ax, by - ay);
  if (len <= 0.0) return;
  rect({(ax + bx) / 2, (ay + by) / 2, std::atan2(by - ay, bx - ax)}, len + width, width, c, z);
}

void DrawList::disc(double x, double y, double radius, Rgba c, double z) {
  constexpr int kSides = 20;
  for (int i = 0; i < kSides; ++i) {
    const double a0 = 2 * std::numbers::pi * i / kSides,
                 a1 = 2 * std::numbers::pi * (i + 1) / kSides;
    triangle(x, y, x + radius * std::cos(a0), y + radius * std::sin(a0), x + radius * std::cos(a1),
             y + radius * std::sin(a1), c, z);
  }
}

void DrawList::line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgba c) {
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  lines.push_back(vertex(a, none, c));
  lines.push_back(vertex(b, none, c));
}

void DrawList::marker(double x, double y, double z, MarkerShape shape, double sizePx, Rgba c) {
  markers.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), c.r, c.g,
                     c.b, c.a, static_cast<float>(sizePx),
                     static_cast<float>(static_cast<int>(shape))});
}

void DrawList::litTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c, Rgba colour) {
  Eigen::Vector3d n = (b - a).cross(c - a);
  const double len = n.norm();
  if (!(len > 0.0)) return;  // degenerate: nothing to see
  n /= len;
  triangles.push_back(vertex(a, n, colour));
  triangles.push_back(vertex(b, n, colour));
  triangles.push_back(vertex(c, n, colour));
}

void DrawList::box(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size, Rgba c) {
  const Eigen::Vector3d h = size / 2.0;
  auto corner = [&](int i) {
    return pose * Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                  (i & 4) ? h.z() : -h.z());
  };
  // Each face as two counter-clockwise triangles seen from outside.
  static constexpr int kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : kFaces) {
    litTriangle(corner(f[0]), corner(f[1]), corner(f[2]), c);
    litTriangle(corner(f[0]), corner(f[2]), corner(f[3]), c);
  }
}

void DrawList::cylinder(const Eigen::Isometry3d& pose, double radius, double length, Rgba c) {
  constexpr int kSides = 24;
  const double h = length / 2.0;
  for (int i = 0; i < kSides; ++i) {
    const double a0 = 2 * std::numbers::pi * i / kSides,
                 a1 = 2 * std::numbers::pi * (i + 1) / kSides;
    const Eigen::Vector3d p0(radius * std::cos(a0), radius * std::sin(a0), 0.0),
        p1(radius * std::cos(a1), radius * std::sin(a1), 0.0), top(0, 0, h), bottom(0, 0, -h);
    // Smooth sides: each vertex gets its radial normal.
    const Eigen::Vector3d n0 = pose.linear() * p0.normalized(),
                          n1 = pose.linear() * p1.normalized();
    const Eigen::Vector3d a = pose * (p0 + bottom), b = pose * (p1 + bottom),
                          cc = pose * (p1 + top), d = pose * (p0 + top);
    for (auto [p, n] : {std::pair{a, n0}, {b, n1}, {cc, n1}, {a, n0}, {cc, n1}, {d, n0}})
      triangles.push_back(vertex(p, n, c));
    litTriangle(pose * top, pose * (p0 + top), pose * (p1 + top), c);
    litTriangle(pose * bottom, pose * (p1 + bottom), pose * (p0 + bottom), c);
  }
}

void DrawList::sphere(const Eigen::Isometry3d& pose, double radius, Rgba c) {
  constexpr int kRings = 10, kSides = 20;
  auto point = [&](int ring, int side) {
    const double t = std::numbers::pi * ring / kRings, p = 2 * std::numbers::pi * side / kSides;
    return Eigen::Vector3d(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
  };
  for (int r = 0; r < kRings; ++r)
    for (int s = 0; s < kSides; ++s) {
      const Eigen::Vector3d u[4] = {point(r, s), point(r + 1, s), point(r + 1, s + 1),
                                    point(r, s + 1)};
      for (int k : {0, 1, 2, 0, 2, 3})
        triangles.push_back(vertex(pose * (radius * u[k]), pose.linear() * u[k], c));
    }
}

}  // namespace pivot::render
