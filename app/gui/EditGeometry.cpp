#include "EditGeometry.h"

#include <algorithm>
#include <cmath>

#include "collision/MeshLoader.h"

namespace pivot::app {
namespace {

constexpr double kMinSide = 0.02;  // meters: a box obstacle never shrinks below this

const int kCornerSigns[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

bool inside(const Pose2& pose, double sx, double sy, const Eigen::Vector2d& p) {
  const Pose2 local = relative(pose, {p.x(), p.y(), 0.0});
  return std::abs(local.x) <= sx / 2 && std::abs(local.y) <= sy / 2;
}

MeshExtent meshExtent(const MeshObstacle& m, MeshExtents& meshes) {
  const std::string key = m.resolved.empty() ? m.file : m.resolved.string();
  auto it = meshes.find(key);
  if (it != meshes.end()) return it->second;
  MeshExtent e;
  try {
    const TriangleMesh mesh = loadTriangleMesh(key);
    double half = 0.0;
    for (const auto& v : mesh.vertices) half = std::max({half, std::abs(v[0]), std::abs(v[1])});
    if (half > 0.0) e.half = half;
  } catch (const std::exception&) {
    // An unreadable mesh keeps the default extent; the scene's problems say why.
  }
  meshes[key] = e;
  return e;
}

}  // namespace

Pose2 selectionPose(const Scene& scene, const Selection& s) {
  switch (s.kind) {
    case Selection::Kind::Start:
      return scene.start;
    case Selection::Kind::Goal:
      return scene.goal;
    case Selection::Kind::Obstacle: {
      if (s.index < 0 || s.index >= static_cast<int>(scene.obstacles.size())) return {};
      const Obstacle& o = scene.obstacles[static_cast<std::size_t>(s.index)];
      if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) return {b->cx, b->cy, b->yaw};
      return std::get<MeshObstacle>(o.shape).pose;
    }
    case Selection::Kind::None:
      break;
  }
  return {};
}

void setSelectionPose(Scene& scene, const Selection& s, const Pose2& pose) {
  switch (s.kind) {
    case Selection::Kind::Start:
      scene.start = pose;
      break;
    case Selection::Kind::Goal:
      scene.goal = pose;
      break;
    case Selection::Kind::Obstacle: {
      if (s.index < 0 || s.index >= static_cast<int>(scene.obstacles.size())) return;
      Obstacle& o = scene.obstacles[static_cast<std::size_t>(s.index)];
      if (auto* b = std::get_if<BoxObstacle>(&o.shape)) {
        b->cx = pose.x;
        b->cy = pose.y;
        b->yaw = pose.yaw;
      } else {
        std::get<MeshObstacle>(o.shape).pose = pose;
      }
      break;
    }
    case Selection::Kind::None:
      break;
  }
}

Eigen::Vector2d selectionSize(const Scene& scene, const Selection& s, MeshExtents& meshes) {
  switch (s.kind) {
    case Selection::Kind::Start:
    case Selection::Kind::Goal:
      return {scene.object_sx, scene.object_sy};
    case Selection::Kind::Obstacle: {
      if (s.index < 0 || s.index >= static_cast<int>(scene.obstacles.size())) return {0, 0};
      const Obstacle& o = scene.obstacles[static_cast<std::size_t>(s.index)];
      if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) return {b->sx, b->sy};
      const MeshObstacle& m = std::get<MeshObstacle>(o.shape);
      const double side = 2.0 * meshExtent(m, meshes).half * m.scale;
      return {side, side};
    }
    case Selection::Kind::None:
      break;
  }
  return {0, 0};
}

bool sameSize(const Scene& a, const Scene& b, const Selection& s) {
  if (s.kind != Selection::Kind::Obstacle) return true;
  const auto i = static_cast<std::size_t>(s.index);
  if (i >= a.obstacles.size() || i >= b.obstacles.size()) return false;
  const auto* ba = std::get_if<BoxObstacle>(&a.obstacles[i].shape);
  const auto* bb = std::get_if<BoxObstacle>(&b.obstacles[i].shape);
  if (ba == nullptr || bb == nullptr) return ba == bb;
  return ba->sx == bb->sx && ba->sy == bb->sy;
}

Selection pickAt(const Scene& scene, const Eigen::Vector2d& point, MeshExtents& meshes) {
  if (inside(scene.start, scene.object_sx, scene.object_sy, point))
    return {Selection::Kind::Start, -1};
  if (inside(scene.goal, scene.object_sx, scene.object_sy, point))
    return {Selection::Kind::Goal, -1};
  for (int i = static_cast<int>(scene.obstacles.size()) - 1; i >= 0; --i) {
    const Selection s{Selection::Kind::Obstacle, i};
    const Eigen::Vector2d size = selectionSize(scene, s, meshes);
    if (inside(selectionPose(scene, s), size.x(), size.y(), point)) return s;
  }
  return {};
}

std::vector<EditHandle> handlesOf(const Scene& scene, const Selection& s, double metersPerPixel,
                                  double handlePx, MeshExtents& meshes) {
  std::vector<EditHandle> out;
  if (s.kind == Selection::Kind::None) return out;
  const Pose2 p = selectionPose(scene, s);
  const Eigen::Vector2d size = selectionSize(scene, s, meshes);
  const Pose2 yaw = compose(p, {size.x() / 2 + handlePx * metersPerPixel, 0.0, 0.0});
  out.push_back({EditHandle::Kind::Yaw, 0, {yaw.x, yaw.y}});
  const bool box =
      s.kind == Selection::Kind::Obstacle &&
      std::holds_alternative<BoxObstacle>(scene.obstacles[static_cast<std::size_t>(s.index)].shape);
  if (box)
    for (int c = 0; c < 4; ++c) {
      const Pose2 q =
          compose(p, {kCornerSigns[c][0] * size.x() / 2, kCornerSigns[c][1] * size.y() / 2, 0.0});
      out.push_back({EditHandle::Kind::Corner, c, {q.x, q.y}});
    }
  return out;
}

EditHandle handleAt(const Scene& scene, const Selection& s, const Eigen::Vector2d& point,
                    double metersPerPixel, double handlePx, double pickPx, MeshExtents& meshes) {
  for (const EditHandle& h : handlesOf(scene, s, metersPerPixel, handlePx, meshes))
    if ((h.at - point).norm() <= pickPx * metersPerPixel) return h;
  return {};
}

void resizeSelection(Scene& scene, const Selection& s, int corner, const Eigen::Vector2d& point) {
  if (s.kind != Selection::Kind::Obstacle) return;
  auto* b = std::get_if<BoxObstacle>(&scene.obstacles[static_cast<std::size_t>(s.index)].shape);
  if (b == nullptr) return;
  const Pose2 pose{b->cx, b->cy, b->yaw};
  const int sx = kCornerSigns[corner][0], sy = kCornerSigns[corner][1];
  // The opposite corner, in the box frame, stays; the dragged one follows the mouse.
  const double ox = -sx * b->sx / 2, oy = -sy * b->sy / 2;
  const Pose2 m = relative(pose, {point.x(), point.y(), 0.0});
  const double nx = sx * std::max(sx * (m.x - ox), kMinSide) + ox;
  const double ny = sy * std::max(sy * (m.y - oy), kMinSide) + oy;
  const Pose2 centre = compose(pose, {(ox + nx) / 2, (oy + ny) / 2, 0.0});
  b->sx = std::abs(nx - ox);
  b->sy = std::abs(ny - oy);
  b->cx = centre.x;
  b->cy = centre.y;
}

}  // namespace pivot::app
