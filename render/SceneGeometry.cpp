#include "SceneGeometry.h"

#include <algorithm>
#include <cmath>

#include "collision/MeshLoader.h"

namespace pivot::render {
namespace {

constexpr double kFootprintSpacing = 0.5;  // meters of robot travel between footprints

// Widths in pixels: thin enough to keep the picture light, thick enough to survive downscaling.
constexpr double kGridPx = 1.0;
constexpr double kOutlinePx = 2.0;
constexpr double kFootprintOutlinePx = 2.0;
constexpr double kTrailPx = 2.5;
constexpr double kFootprintPx = 1.25;
constexpr double kSupportEdgePx = 3.0;
constexpr double kRegraspMarkerPx = 12.0;

// Heights of the floor markings, apart enough not to fight in the perspective view's depth
// buffer; the top view draws them in this order anyway.
constexpr double kGridZ = 0.001;
constexpr double kTrailZ = 0.004;
constexpr double kFootprintZ = 0.006;
constexpr double kGoalZ = 0.008;

Eigen::Isometry3d placed(const Pose2& p, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p.x, p.y, z));
  t.rotate(Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

// Draws the mesh but its floor (what lies at or below the floor tolerance, such as a room's
// floor slab: the floor is drawn already, and a slab over it would hide the markings on it);
// returns its top's height.
double addMesh(const TriangleMesh& mesh, const MeshObstacle& m, DrawList& out) {
  const Eigen::Isometry3d pose = placed(m.pose, 0.0);
  auto vertex = [&](int i) {
    const auto& v = mesh.vertices[static_cast<std::size_t>(i)];
    return pose * (m.scale * Eigen::Vector3d(v[0], v[1], v[2]));
  };
  double top = 0.0;
  for (const auto& v : mesh.vertices) top = std::max(top, m.scale * v[2]);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = vertex(t[0]), b = vertex(t[1]), c = vertex(t[2]);
    if (std::max({a.z(), b.z(), c.z()}) <= kFloorTolerance) continue;
    out.litTriangle(a, b, c, palette::kObstacle);
  }
  return top;
}

// The supporting edge of grasp g with the box at `object`: along the grasped face, at the floor.
void addSupportEdge(const Scene& scene, const Pose2& object, int grasp, double width,
                    DrawList& out) {
  const Pose2 edge = edgePoseForGrasp(scene, object, grasp);
  // The face runs across the edge frame's x axis: its length is the box side along frame y.
  const double across = std::abs(std::cos(wrapAngle(edge.yaw - object.yaw)));
  const double length = across > 0.5 ? scene.object_sy : scene.object_sx;
  const Pose2 a = compose(edge, {0.0, -length / 2, 0.0}), b = compose(edge, {0.0, length / 2, 0.0});
  out.segment(a.x, a.y, b.x, b.y, width, palette::kSupportEdge, kGoalZ + 0.002);
}

}  // namespace

Status buildRoom(const Scene& scene, const CameraView& camera, const LayerSet& layers,
                 DrawList& out, const std::vector<Footprint>* footprints) {
  const double px = camera.metersPerPixel;
  const Bounds& b = scene.bounds;
  const double bw = b.xmax - b.xmin, bh = b.ymax - b.ymin;

  out.rect({b.xmin + bw / 2, b.ymin + bh / 2, 0.0}, bw, bh, palette::kFloor);
  if (layers.has(Layer::Grid)) {
    for (double x = std::ceil(b.xmin); x <= b.xmax; x += 1.0)
      out.segment(x, b.ymin, x, b.ymax, kGridPx * px, palette::kGrid, kGridZ);
    for (double y = std::ceil(b.ymin); y <= b.ymax; y += 1.0)
      out.segment(b.xmin, y, b.xmax, y, kGridPx * px, palette::kGrid, kGridZ);
  }
  // The outline sits just outside the bounds: the walls that keep everything in.
  const double ow = kOutlinePx * px;
  out.rectOutline({b.xmin + bw / 2, b.ymin + bh / 2, 0.0}, bw + 2 * ow, bh + 2 * ow, ow,
                  palette::kBoundsOutline, kGridZ);

  double tallest = planningBand(scene).top;
  if (layers.has(Layer::Obstacles)) {
    for (const Obstacle& o : scene.obstacles) {
      if (const auto* box = std::get_if<BoxObstacle>(&o.shape)) {
        out.box(placed({box->cx, box->cy, box->yaw}, box->height / 2),
                {box->sx, box->sy, box->height}, palette::kObstacle);
        tallest = std::max(tallest, box->height);
      } else {
        const auto& mesh = std::get<MeshObstacle>(o.shape);
        try {
          tallest = std::max(
              tallest,
              addMesh(loadTriangleMesh(mesh.resolved.empty() ? std::filesystem::path(mesh.file)
                                                             : mesh.resolved),
                      mesh, out));
        } catch (const std::exception& e) {
          return Status::failed(e.what());
        }
      }
    }
  }
  if (footprints != nullptr && layers.has(Layer::Footprints)) {
    const double w = kFootprintOutlinePx * px, z = tallest + 0.01;
    const auto polyline = [&](const std::vector<Point2>& points, bool closed) {
      for (std::size_t i = 0; i + 1 < points.size() + (closed ? 1 : 0); ++i) {
        const Point2& a = points[i];
        const Point2& c = points[(i + 1) % points.size()];
        out.segment(a[0], a[1], c[0], c[1], w, palette::kFootprintOutline, z);
      }
    };
    for (std::size_t i = 0; i < footprints->size() && i < scene.obstacles.size(); ++i) {
      for (const FootprintPolygon& p : (*footprints)[i].polygons) {
        polyline(p.outer, true);
        for (const auto& hole : p.holes) polyline(hole, true);
      }
      for (const auto& line : (*footprints)[i].lines) polyline(line, false);
    }
  }
  return Status::success();
}

void buildPlanTrails(const Scene& scene, const Plan& plan, const CameraView& camera,
                     DrawList& out) {
  const double px = camera.metersPerPixel;
  for (const PlanSegment& seg : plan.segments) {
    const bool transfer = seg.type == PlanSegment::Type::Transfer;
    const Rgba trail = transfer ? palette::kTransferTrail : palette::kTransitTrail;
    for (std::size_t i = 1; i < seg.samples.size(); ++i) {
      const Pose2& a = transfer ? seg.samples[i - 1].object : seg.samples[i - 1].robot;
      const Pose2& c = transfer ? seg.samples[i].object : seg.samples[i].robot;
      out.segment(a.x, a.y, c.x, c.y, kTrailPx * px, trail, kTrailZ);
    }
  }
  const Rect f = walkingFootprint(scene.robot);
  for (const PlanSegment& seg : plan.segments) {
    // A footprint at the segment's start, then every kFootprintSpacing of walking.
    double travelled = kFootprintSpacing;
    for (std::size_t i = 0; i < seg.samples.size(); ++i) {
      if (i > 0) travelled += planarDistance(seg.samples[i - 1].robot, seg.samples[i].robot);
      if (travelled >= kFootprintSpacing) {
        out.rectOutline(compose(seg.samples[i].robot, f.center), f.sx, f.sy, kFootprintPx * px,
                        palette::kFootprint, kFootprintZ);
        travelled = 0.0;
      }
    }
  }
}

void buildRegraspMarkers(const Plan& plan, DrawList& out) {
  for (const PlanSegment& seg : plan.segments)
    if (seg.type == PlanSegment::Type::Transit && !seg.samples.empty()) {
      const Pose2& p = seg.samples.front().robot;
      out.marker(p.x, p.y, 0.05, MarkerShape::Disc, kRegraspMarkerPx + 4, palette::kRegraspRing);
      out.marker(p.x, p.y, 0.05, MarkerShape::Disc, kRegraspMarkerPx, palette::kRegrasp);
    }
}

void buildBoxes(const Scene& scene, const Plan* plan, const PlanState* state,
                const CameraView& camera, DrawList& out, const Eigen::Isometry3d* boxPose) {
  const double px = camera.metersPerPixel;
  const double sx = scene.object_sx, sy = scene.object_sy, sz = scene.object_sz;
  out.rect(scene.goal, sx, sy, palette::kGoalBox, kGoalZ);
  out.rectOutline(scene.goal, sx, sy, kOutlinePx * px, palette::kGoalOutline, kGoalZ + 0.001);

  // Which grasp holds the box at start and at goal: the plan's first and last transfers.
  int firstGrasp = -1, lastGrasp = -1;
  if (plan != nullptr)
    for (const PlanSegment& seg : plan->segments)
      if (seg.type == PlanSegment::Type::Transfer) {
        if (firstGrasp < 0) firstGrasp = seg.grasp;
        lastGrasp = seg.grasp;
      }
  if (lastGrasp >= 0) addSupportEdge(scene, scene.goal, lastGrasp, kSupportEdgePx * px, out);

  if (boxPose != nullptr) {
    out.box(*boxPose, {sx, sy, sz}, palette::kStartBox);
    return;
  }
  Pose2 box = scene.start;
  int grasp = firstGrasp;
  if (state != nullptr && state->segment >= 0) {
    box = state->object;
    const PlanSegment& seg = plan->segments[static_cast<std::size_t>(state->segment)];
    grasp = state->holding ? seg.grasp : -1;
  }
  out.box(placed(box, sz / 2), {sx, sy, sz}, palette::kStartBox);
  if (grasp >= 0) {
    // On the box's top in the top view, on the floor beside it in perspective.
    DrawList edge;
    addSupportEdge(scene, box, grasp, kSupportEdgePx * px, edge);
    for (Vertex& v : edge.triangles)
      if (camera.topDown) v.z += static_cast<float>(sz);
    out.triangles.insert(out.triangles.end(), edge.triangles.begin(), edge.triangles.end());
  }
}

void buildRobotFootprint(const Scene& scene, const Pose2& robot, const CameraView& camera,
                         DrawList& out) {
  const Rect f = walkingFootprint(scene.robot);
  const Pose2 p = compose(robot, f.center);
  Rgba fill = palette::kFootprint;
  fill.a = 0.35f;
  out.rect(p, f.sx, f.sy, fill, kGoalZ + 0.004);
  out.rectOutline(p, f.sx, f.sy, 2.0 * camera.metersPerPixel, palette::kFootprint, kGoalZ + 0.005);
  // A notch at the front says which way the robot faces.
  const Pose2 front = compose(robot, {f.center.x + f.sx / 2, 0.0, 0.0});
  out.disc(front.x, front.y, 4.0 * camera.metersPerPixel, palette::kFootprint, kGoalZ + 0.006);
}

}  // namespace pivot::render
