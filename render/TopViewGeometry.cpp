#include "TopViewGeometry.h"

#include <cmath>
#include <numbers>

#include "collision/MeshLoader.h"

namespace pivot::render {
namespace {

constexpr double kFootprintSpacing = 0.5;  // meters of robot travel between footprints

// Widths in pixels: thin enough to keep the picture light, thick enough to survive downscaling.
constexpr double kGridPx = 1.0;
constexpr double kOutlinePx = 2.0;
constexpr double kTrailPx = 2.5;
constexpr double kFootprintPx = 1.25;
constexpr double kRegraspRadiusPx = 5.0;

void addMesh(const TriangleMesh& mesh, const MeshObstacle& m, TriangleList& out) {
  const double c = std::cos(m.pose.yaw), s = std::sin(m.pose.yaw);
  auto place = [&](int i, double& x, double& y) {
    const auto& v = mesh.vertices[static_cast<std::size_t>(i)];
    const double px = v[0] * m.scale, py = v[1] * m.scale;
    x = m.pose.x + c * px - s * py;
    y = m.pose.y + s * px + c * py;
  };
  for (const auto& t : mesh.triangles) {
    double ax, ay, bx, by, cx, cy;
    place(t[0], ax, ay);
    place(t[1], bx, by);
    place(t[2], cx, cy);
    out.triangle(ax, ay, bx, by, cx, cy, palette::kObstacle);
  }
}

void addFootprint(const Scene& scene, const Pose2& robot, double width, TriangleList& out) {
  const Rect f = walkingFootprint(scene.robot);
  out.rectOutline(compose(robot, f.center), f.sx, f.sy, width, palette::kFootprint);
}

}  // namespace

void TriangleList::triangle(double ax, double ay, double bx, double by, double cx, double cy,
                            Rgba c) {
  for (auto [x, y] : {std::pair{ax, ay}, std::pair{bx, by}, std::pair{cx, cy}})
    vertices.push_back({static_cast<float>(x), static_cast<float>(y), c.r, c.g, c.b, c.a});
}

void TriangleList::rect(const Pose2& pose, double sx, double sy, Rgba c) {
  const double cs = std::cos(pose.yaw), sn = std::sin(pose.yaw);
  double px[4], py[4];
  const double hx[4] = {-sx / 2, sx / 2, sx / 2, -sx / 2},
               hy[4] = {-sy / 2, -sy / 2, sy / 2, sy / 2};
  for (int i = 0; i < 4; ++i) {
    px[i] = pose.x + cs * hx[i] - sn * hy[i];
    py[i] = pose.y + sn * hx[i] + cs * hy[i];
  }
  triangle(px[0], py[0], px[1], py[1], px[2], py[2], c);
  triangle(px[0], py[0], px[2], py[2], px[3], py[3], c);
}

void TriangleList::rectOutline(const Pose2& pose, double sx, double sy, double width, Rgba c) {
  // Four bands inside the rectangle's edge, so the outline never pokes out of the shape.
  const double w = std::min({width, sx / 2, sy / 2});
  auto band = [&](double dx, double dy, double bx, double by) {
    rect(compose(pose, {dx, dy, 0.0}), bx, by, c);
  };
  band(0.0, (sy - w) / 2, sx, w);
  band(0.0, -(sy - w) / 2, sx, w);
  band((sx - w) / 2, 0.0, w, sy - 2 * w);
  band(-(sx - w) / 2, 0.0, w, sy - 2 * w);
}

void TriangleList::segment(double ax, double ay, double bx, double by, double width, Rgba c) {
  const double len = std::hypot(bx - ax, by - ay);
  if (len <= 0.0) return;
  // Extended by half a width at both ends, so consecutive segments of a polyline join.
  rect({(ax + bx) / 2, (ay + by) / 2, std::atan2(by - ay, bx - ax)}, len + width, width, c);
}

void TriangleList::disc(double x, double y, double radius, Rgba c) {
  constexpr int kSides = 20;
  for (int i = 0; i < kSides; ++i) {
    const double a0 = 2 * std::numbers::pi * i / kSides,
                 a1 = 2 * std::numbers::pi * (i + 1) / kSides;
    triangle(x, y, x + radius * std::cos(a0), y + radius * std::sin(a0), x + radius * std::cos(a1),
             y + radius * std::sin(a1), c);
  }
}

Status buildTopView(const Scene& scene, const Plan* plan, const TopCamera& camera,
                    TriangleList& out) {
  const double px = camera.metersPerPixel;
  const Bounds& b = scene.bounds;
  const double bw = b.xmax - b.xmin, bh = b.ymax - b.ymin;

  out.rect({b.xmin + bw / 2, b.ymin + bh / 2, 0.0}, bw, bh, palette::kFloor);
  for (double x = std::ceil(b.xmin); x <= b.xmax; x += 1.0)
    out.segment(x, b.ymin, x, b.ymax, kGridPx * px, palette::kGrid);
  for (double y = std::ceil(b.ymin); y <= b.ymax; y += 1.0)
    out.segment(b.xmin, y, b.xmax, y, kGridPx * px, palette::kGrid);
  // The outline sits just outside the bounds: the walls that keep everything in.
  const double ow = kOutlinePx * px;
  out.rectOutline({b.xmin + bw / 2, b.ymin + bh / 2, 0.0}, bw + 2 * ow, bh + 2 * ow, ow,
                  palette::kBoundsOutline);

  for (const Obstacle& o : scene.obstacles) {
    if (const auto* box = std::get_if<BoxObstacle>(&o.shape)) {
      out.rect({box->cx, box->cy, box->yaw}, box->sx, box->sy, palette::kObstacle);
    } else {
      const auto& mesh = std::get<MeshObstacle>(o.shape);
      try {
        addMesh(loadTriangleMesh(mesh.resolved.empty() ? std::filesystem::path(mesh.file)
                                                       : mesh.resolved),
                mesh, out);
      } catch (const std::exception& e) {
        return Status::failed(e.what());
      }
    }
  }

  if (plan != nullptr) {
    for (const PlanSegment& seg : plan->segments) {
      const bool transfer = seg.type == PlanSegment::Type::Transfer;
      const Rgba trail = transfer ? palette::kTransferTrail : palette::kTransitTrail;
      for (std::size_t i = 1; i < seg.samples.size(); ++i) {
        const Pose2& a = transfer ? seg.samples[i - 1].object : seg.samples[i - 1].robot;
        const Pose2& c = transfer ? seg.samples[i].object : seg.samples[i].robot;
        out.segment(a.x, a.y, c.x, c.y, kTrailPx * px, trail);
      }
    }
    for (const PlanSegment& seg : plan->segments) {
      // A footprint at the segment's start, then every kFootprintSpacing of walking.
      double travelled = kFootprintSpacing;
      for (std::size_t i = 0; i < seg.samples.size(); ++i) {
        if (i > 0) travelled += planarDistance(seg.samples[i - 1].robot, seg.samples[i].robot);
        if (travelled >= kFootprintSpacing) {
          addFootprint(scene, seg.samples[i].robot, kFootprintPx * px, out);
          travelled = 0.0;
        }
      }
    }
  }

  const double osx = scene.object_sx, osy = scene.object_sy;
  out.rect(scene.goal, osx, osy, palette::kGoalBox);
  out.rectOutline(scene.goal, osx, osy, kOutlinePx * px, palette::kGoalOutline);
  out.rect(scene.start, osx, osy, palette::kStartBox);

  if (plan != nullptr) {
    for (const PlanSegment& seg : plan->segments)
      if (seg.type == PlanSegment::Type::Transit && !seg.samples.empty()) {
        const Pose2& p = seg.samples.front().robot;
        out.disc(p.x, p.y, (kRegraspRadiusPx + 1.5) * px, palette::kRegraspRing);
        out.disc(p.x, p.y, kRegraspRadiusPx * px, palette::kRegrasp);
      }
  }
  return Status::success();
}

}  // namespace pivot::render
