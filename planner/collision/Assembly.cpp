#include "collision/Assembly.h"

#include <algorithm>
#include <cmath>

namespace pivot {

Assembly makeAssembly(std::vector<PrismPart> parts) {
  Assembly a;
  for (const PrismPart& p : parts) {
    for (double u : {-0.5, 0.5}) {
      for (double v : {-0.5, 0.5}) {
        const Pose2 corner = compose(p.pose, {u * p.sx, v * p.sy, 0.0});
        a.radius = std::max(a.radius, std::hypot(corner.x, corner.y));
      }
    }
  }
  a.parts = std::move(parts);
  return a;
}

Assembly reanchored(const Assembly& a, const Pose2& newOrigin) {
  const Pose2 inv = inverse(newOrigin);
  std::vector<PrismPart> parts = a.parts;
  for (PrismPart& p : parts) p.pose = compose(inv, p.pose);
  return makeAssembly(std::move(parts));
}

namespace {

PrismPart boxPart(const Scene& scene) {
  return {{0.0, 0.0, 0.0}, scene.object_sx, scene.object_sy, scene.object_sz};
}

PrismPart holdingPart(const Scene& scene, int grasp) {
  const Rect r = holdingFootprint(scene.robot);
  return {compose(scene.grasps.at(static_cast<std::size_t>(grasp)), r.center), r.sx, r.sy,
          scene.robot.height};
}

}  // namespace

Assembly objectAssembly(const Scene& scene) {
  return makeAssembly({boxPart(scene)});
}

Assembly transferAssembly(const Scene& scene, int grasp) {
  return makeAssembly({boxPart(scene), holdingPart(scene, grasp)});
}

Assembly holdingRobotAssembly(const Scene& scene, int grasp) {
  return makeAssembly({holdingPart(scene, grasp)});
}

Assembly walkingAssembly(const Scene& scene) {
  const Rect r = walkingFootprint(scene.robot);
  return makeAssembly({{r.center, r.sx, r.sy, scene.robot.height}});
}

PrismPart objectPrismAt(const Scene& scene, const Pose2& object) {
  return {object, scene.object_sx, scene.object_sy, scene.object_sz};
}

}  // namespace pivot
