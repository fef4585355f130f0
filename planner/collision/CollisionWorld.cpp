#include "collision/CollisionWorld.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <limits>

#include "collision/MeshLoader.h"
#include "collision/RectDistance.h"
#include "collision/SolidShape.h"
#include "scene/JsonReader.h"

namespace pivot {

namespace {

fcl::Transform3d prismTransform(const Pose2& pose, double height) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() << pose.x, pose.y, height / 2.0;
  return t;
}

struct StaticObject {
  std::string name;
  std::unique_ptr<fcl::CollisionObjectd> object;
};

}  // namespace

struct CollisionWorld::Impl {
  // Every static object in FCL, named; boxes and the bounds' walls also as floor rectangles.
  std::vector<StaticObject> obstacles;
  // Box prisms standing on the floor overlap any other such prism in height, so their exact 2D
  // footprint distance is the prisms' distance: much faster than FCL's general algorithms.
  std::vector<FloorRect> rects;
  std::vector<std::size_t> rectObstacle;  // rect -> index in `obstacles`
  // Meshes may have any shape in 3D: they stay with FCL.
  fcl::DynamicAABBTreeCollisionManagerd meshes;
  bool hasMeshes = false;

  // Box shapes of moving parts, kept so queries do not allocate.
  struct CachedBox {
    double sx, sy, h;
    std::shared_ptr<fcl::Boxd> shape;
  };
  mutable std::vector<CachedBox> boxes;

  std::shared_ptr<fcl::Boxd> box(double sx, double sy, double h) const {
    for (const CachedBox& c : boxes)
      if (c.sx == sx && c.sy == sy && c.h == h) return c.shape;
    boxes.push_back({sx, sy, h, std::make_shared<fcl::Boxd>(sx, sy, h)});
    return boxes.back().shape;
  }

  fcl::CollisionObjectd placed(const PrismPart& part, const Pose2& frame) const {
    const Pose2 world = compose(frame, part.pose);
    fcl::CollisionObjectd o(box(part.sx, part.sy, part.height), prismTransform(world, part.height));
    o.computeAABB();
    return o;
  }
};

namespace {

struct CollideData {
  bool hit = false;
};

bool collideCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* cdata) {
  auto* data = static_cast<CollideData*>(cdata);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a, b, request, result);
  data->hit = result.isCollision();
  return data->hit;  // stop at the first contact
}

struct DistanceData {
  double best = std::numeric_limits<double>::infinity();
};

bool distanceCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* cdata,
                      double& dist) {
  auto* data = static_cast<DistanceData*>(cdata);
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(a, b, request, result);
  data->best = std::min(data->best, result.min_distance);
  dist = data->best;
  return data->best <= 0.0;  // in contact: nothing smaller matters
}

}  // namespace

CollisionWorld::CollisionWorld(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& obstacle = scene.obstacles[i];
    std::unique_ptr<fcl::CollisionObjectd> object;
    if (const auto* b = std::get_if<BoxObstacle>(&obstacle.shape)) {
      object = std::make_unique<fcl::CollisionObjectd>(
          std::make_shared<fcl::Boxd>(b->sx, b->sy, b->height),
          prismTransform({b->cx, b->cy, b->yaw}, b->height));
      impl_->rects.push_back(FloorRect::make({b->cx, b->cy, b->yaw}, b->sx, b->sy));
      impl_->rectObstacle.push_back(impl_->obstacles.size());
    } else {
      const auto& m = std::get<MeshObstacle>(obstacle.shape);
      TriangleMesh mesh;
      try {
        mesh = loadTriangleMesh(m.resolved);
      } catch (const InputError& e) {
        const std::string where =
            scene.source.string() + ": obstacles[" + std::to_string(i) + "].mesh.file: ";
        throw InputError(where + e.what());
      }
      auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Vector3d> points;
      points.reserve(mesh.vertices.size());
      for (const auto& v : mesh.vertices)
        points.emplace_back(v[0] * m.scale, v[1] * m.scale, v[2] * m.scale);
      std::vector<fcl::Triangle> triangles;
      triangles.reserve(mesh.triangles.size());
      for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
      model->beginModel();
      model->addSubModel(points, triangles);
      model->endModel();
      fcl::Transform3d t = prismTransform(m.pose, 0.0);
      object = std::make_unique<fcl::CollisionObjectd>(model, t);
      object->computeAABB();
      impl_->meshes.registerObject(object.get());
      impl_->hasMeshes = true;
    }
    object->computeAABB();
    impl_->obstacles.push_back({obstacle.name, std::move(object)});
  }
  for (const BoxObstacle& wall : boundsWalls(scene.bounds)) {
    auto object = std::make_unique<fcl::CollisionObjectd>(
        std::make_shared<fcl::Boxd>(wall.sx, wall.sy, wall.height),
        prismTransform({wall.cx, wall.cy, wall.yaw}, wall.height));
    object->computeAABB();
    impl_->rects.push_back(FloorRect::make({wall.cx, wall.cy, wall.yaw}, wall.sx, wall.sy));
    impl_->rectObstacle.push_back(impl_->obstacles.size());
    impl_->obstacles.push_back({kBoundsName, std::move(object)});
  }
  impl_->meshes.setup();
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

bool CollisionWorld::collides(const Assembly& a, const Pose2& frame, const PrismPart* also) const {
  ++counters_.collision;
  const std::optional<FloorRect> other =
      also ? std::optional<FloorRect>(FloorRect::make(also->pose, also->sx, also->sy))
           : std::nullopt;
  for (const PrismPart& part : a.parts) {
    const FloorRect r = FloorRect::make(compose(frame, part.pose), part.sx, part.sy);
    for (const FloorRect& o : impl_->rects) {
      if (r.maxX < o.minX || o.maxX < r.minX || r.maxY < o.minY || o.maxY < r.minY) continue;
      if (rectsOverlap(r, o)) return true;
    }
    if (other && rectsOverlap(r, *other)) return true;
    if (impl_->hasMeshes) {
      fcl::CollisionObjectd o = impl_->placed(part, frame);
      CollideData data;
      impl_->meshes.collide(&o, &data, collideCallback);
      if (data.hit) return true;
    }
  }
  return false;
}

double CollisionWorld::distance(const Assembly& a, const Pose2& frame,
                                const PrismPart* also) const {
  ++counters_.distance;
  const std::optional<FloorRect> other =
      also ? std::optional<FloorRect>(FloorRect::make(also->pose, also->sx, also->sy))
           : std::nullopt;
  double best = std::numeric_limits<double>::infinity();
  for (const PrismPart& part : a.parts) {
    const FloorRect r = FloorRect::make(compose(frame, part.pose), part.sx, part.sy);
    for (const FloorRect& o : impl_->rects) {
      // The gap between bounding boxes is a lower bound: skip what cannot beat the best.
      const double gx = std::max({o.minX - r.maxX, r.minX - o.maxX, 0.0});
      const double gy = std::max({o.minY - r.maxY, r.minY - o.maxY, 0.0});
      if (gx * gx + gy * gy >= best * best) continue;
      best = std::min(best, rectDistance(r, o));
      if (best <= 0.0) return 0.0;
    }
    if (other) best = std::min(best, rectDistance(r, *other));
    if (impl_->hasMeshes) {
      fcl::CollisionObjectd o = impl_->placed(part, frame);
      DistanceData data;
      data.best = best;
      impl_->meshes.distance(&o, &data, distanceCallback);
      best = std::min(best, data.best);
    }
    if (best <= 0.0) return 0.0;
  }
  return best;
}

std::vector<std::string> CollisionWorld::obstaclesHit(const Assembly& a, const Pose2& frame) const {
  std::vector<std::string> names;
  for (const StaticObject& s : impl_->obstacles) {
    for (const PrismPart& part : a.parts) {
      ++counters_.collision;
      fcl::CollisionObjectd o = impl_->placed(part, frame);
      CollideData data;
      if (collideCallback(&o, s.object.get(), &data)) {
        if (std::find(names.begin(), names.end(), s.name) == names.end()) names.push_back(s.name);
        break;
      }
    }
  }
  return names;
}

std::string CollisionWorld::obstacleTouching(const Solid& solid) const {
  ++counters_.collision;
  fcl::CollisionObjectd o(solidGeometry(solid), solid.pose);
  o.computeAABB();
  for (const StaticObject& s : impl_->obstacles) {
    if (!o.getAABB().overlap(s.object->getAABB())) continue;
    CollideData data;
    if (collideCallback(&o, s.object.get(), &data)) return s.name;
  }
  return {};
}

std::string CollisionWorld::nearestObstacle(const Assembly& a, const Pose2& frame,
                                            const PrismPart* also) const {
  std::string name;
  double best = std::numeric_limits<double>::infinity();
  for (const PrismPart& part : a.parts) {
    fcl::CollisionObjectd o = impl_->placed(part, frame);
    for (const StaticObject& s : impl_->obstacles) {
      DistanceData data;
      double dist = 0.0;
      distanceCallback(&o, s.object.get(), &data, dist);
      if (data.best < best) {
        best = data.best;
        name = s.name;
      }
    }
    if (also) {
      fcl::CollisionObjectd box = impl_->placed(*also, {});
      DistanceData data;
      double dist = 0.0;
      distanceCallback(&o, &box, &data, dist);
      if (data.best < best) {
        best = data.best;
        name = "the box";
      }
    }
  }
  return name;
}

}  // namespace pivot
