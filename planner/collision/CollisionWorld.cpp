#include "collision/CollisionWorld.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <limits>

#include "collision/MeshLoader.h"
#include "collision/RectDistance.h"
#include "collision/SolidShape.h"
#include "error/InputError.h"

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

// The mesh's triangles that are not floor, placed in the world, for 3D queries.
std::unique_ptr<fcl::CollisionObjectd> meshObject(const TriangleMesh& mesh, const MeshObstacle& m,
                                                  double floor) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points;
  points.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices)
    points.emplace_back(v[0] * m.scale, v[1] * m.scale, v[2] * m.scale);
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const double top = std::max({points[static_cast<std::size_t>(t[0])].z(),
                                 points[static_cast<std::size_t>(t[1])].z(),
                                 points[static_cast<std::size_t>(t[2])].z()});
    if (top > floor) triangles.emplace_back(t[0], t[1], t[2]);
  }
  if (triangles.empty()) return nullptr;
  model->beginModel();
  model->addSubModel(points, triangles);
  model->endModel();
  auto object = std::make_unique<fcl::CollisionObjectd>(model, prismTransform(m.pose, 0.0));
  object->computeAABB();
  return object;
}

}  // namespace

struct CollisionWorld::Impl {
  // Every obstacle's footprint (scene order, then the bounds' four walls) and their index.
  std::vector<Footprint> footprints;
  std::vector<std::string> names;
  FootprintIndex index;
  HeightBand band;

  // The obstacles in 3D, made on the first 3D query: a mesh's BVH takes longer to build than
  // its footprint, and planning never needs it. What they are made of waits here until then,
  // one per footprint (a box, or a mesh and its placement).
  struct Source {
    BoxObstacle box;
    std::shared_ptr<const TriangleMesh> mesh;  ///< null for a box
    MeshObstacle placement;
  };
  std::vector<Source> sources;
  mutable std::vector<StaticObject> solids;
  mutable bool solidsBuilt = false;

  void buildSolids() const {
    if (solidsBuilt) return;
    solidsBuilt = true;
    for (std::size_t f = 0; f < sources.size(); ++f) {
      const Source& s = sources[f];
      std::unique_ptr<fcl::CollisionObjectd> object;
      if (s.mesh) {
        object = meshObject(*s.mesh, s.placement, band.floor);
      } else if (s.box.height > band.floor) {
        const BoxObstacle& b = s.box;
        object = std::make_unique<fcl::CollisionObjectd>(
            std::make_shared<fcl::Boxd>(b.sx, b.sy, b.height),
            prismTransform({b.cx, b.cy, b.yaw}, b.height));
        object->computeAABB();
      }
      if (object) solids.push_back({names[f], std::move(object)});
    }
  }
};

CollisionWorld::CollisionWorld(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  impl_->band = planningBand(scene);
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& obstacle = scene.obstacles[i];
    impl_->names.push_back(obstacle.name);
    if (const auto* b = std::get_if<BoxObstacle>(&obstacle.shape)) {
      impl_->footprints.push_back(boxFootprint(*b, impl_->band));
      impl_->sources.push_back({*b, nullptr, {}});
      continue;
    }
    const auto& m = std::get<MeshObstacle>(obstacle.shape);
    auto mesh = std::make_shared<TriangleMesh>();
    try {
      *mesh = loadTriangleMesh(m.resolved);
    } catch (const InputError& e) {
      const std::string where =
          scene.source.string() + ": obstacles[" + std::to_string(i) + "].mesh.file: ";
      throw InputError(where + e.what());
    }
    impl_->footprints.push_back(meshFootprint(*mesh, m.pose, m.scale, impl_->band));
    impl_->sources.push_back({{}, std::move(mesh), m});
  }
  for (const BoxObstacle& wall : boundsWalls(scene.bounds)) {
    impl_->sources.push_back({wall, nullptr, {}});
    impl_->names.push_back(kBoundsName);
    impl_->footprints.push_back(rectangleFootprint({wall.cx, wall.cy, wall.yaw}, wall.sx, wall.sy));
  }
  impl_->index = FootprintIndex(impl_->footprints);
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

const std::vector<Footprint>& CollisionWorld::footprints() const {
  return impl_->footprints;
}
const FootprintIndex& CollisionWorld::footprintIndex() const {
  return impl_->index;
}

bool CollisionWorld::collides(const Assembly& a, const Pose2& frame, const PrismPart* also) const {
  ++counters_.collision;
  const std::optional<FloorRect> other =
      also ? std::optional<FloorRect>(FloorRect::make(also->pose, also->sx, also->sy))
           : std::nullopt;
  for (const PrismPart& part : a.parts) {
    const FloorRect r = FloorRect::make(compose(frame, part.pose), part.sx, part.sy);
    if (impl_->index.overlaps(r)) return true;
    if (other && rectsOverlap(r, *other)) return true;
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
    best = std::min(best, impl_->index.distance(r, best));
    if (other) best = std::min(best, rectDistance(r, *other));
    if (best <= 0.0) return 0.0;
  }
  return best;
}

std::vector<std::string> CollisionWorld::obstaclesHit(const Assembly& a, const Pose2& frame) const {
  ++counters_.collision;
  std::vector<int> hit;
  for (const PrismPart& part : a.parts) {
    const std::vector<int> t =
        impl_->index.touching(FloorRect::make(compose(frame, part.pose), part.sx, part.sy));
    hit.insert(hit.end(), t.begin(), t.end());
  }
  std::sort(hit.begin(), hit.end());
  std::vector<std::string> names;
  for (int f : hit) {
    const std::string& name = impl_->names[static_cast<std::size_t>(f)];
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

std::string CollisionWorld::obstacleTouching(const Solid& solid) const {
  ++counters_.collision;
  impl_->buildSolids();
  fcl::CollisionObjectd o(solidGeometry(solid), solid.pose);
  o.computeAABB();
  for (const StaticObject& s : impl_->solids) {
    if (!o.getAABB().overlap(s.object->getAABB())) continue;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&o, s.object.get(), request, result);
    if (result.isCollision()) return s.name;
  }
  return {};
}

std::string CollisionWorld::nearestObstacle(const Assembly& a, const Pose2& frame,
                                            const PrismPart* also) const {
  std::string name;
  double best = std::numeric_limits<double>::infinity();
  const std::optional<FloorRect> other =
      also ? std::optional<FloorRect>(FloorRect::make(also->pose, also->sx, also->sy))
           : std::nullopt;
  for (const PrismPart& part : a.parts) {
    const FloorRect r = FloorRect::make(compose(frame, part.pose), part.sx, part.sy);
    const auto [f, d] = impl_->index.nearestFootprint(r);
    if (f >= 0 && d < best) {
      best = d;
      name = impl_->names[static_cast<std::size_t>(f)];
    }
    if (other) {
      const double db = rectDistance(r, *other);
      if (db < best) {
        best = db;
        name = "the box";
      }
    }
  }
  return name;
}

}  // namespace pivot
