#include "collision/Assembly.h"

#include <algorithm>
#include <array>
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

// The hands and wrists beside the box's side faces, next to the grasped face: wider than the
// box and the robot's footprint.
std::array<PrismPart, 2> handParts(const Scene& scene, int grasp) {
  const Pose2& robot = scene.grasps.at(static_cast<std::size_t>(grasp));
  const double c = std::abs(std::cos(robot.yaw));
  const double s = std::abs(std::sin(robot.yaw));
  const double faceWidth = c * scene.object_sy + s * scene.object_sx;
  const RobotSpec& spec = scene.robot;
  const double near = edgeInRobotFrame(spec).x;
  std::array<PrismPart, 2> hands;
  for (int side = 0; side < 2; ++side) {
    const double y = (side == 0 ? 1.0 : -1.0) * (faceWidth / 2.0 + spec.hand_width / 2.0);
    hands[static_cast<std::size_t>(side)] = {compose(robot, {near + spec.hand_depth / 2.0, y, 0.0}),
                                             spec.hand_depth, spec.hand_width, spec.height};
  }
  return hands;
}

}  // namespace

Assembly objectAssembly(const Scene& scene) {
  return makeAssembly({boxPart(scene)});
}

Assembly transferAssembly(const Scene& scene, int grasp) {
  const std::array<PrismPart, 2> hands = handParts(scene, grasp);
  return makeAssembly({boxPart(scene), holdingPart(scene, grasp), hands[0], hands[1]});
}

Assembly transferAssemblyInEdgeFrame(const Scene& scene, int grasp) {
  return reanchored(
      transferAssembly(scene, grasp),
      compose(scene.grasps[static_cast<std::size_t>(grasp)], edgeInRobotFrame(scene.robot)));
}

Assembly holdingRobotAssembly(const Scene& scene, int grasp) {
  const std::array<PrismPart, 2> hands = handParts(scene, grasp);
  return makeAssembly({holdingPart(scene, grasp), hands[0], hands[1]});
}

Assembly walkingAssembly(const Scene& scene) {
  const RobotSpec& spec = scene.robot;
  const Rect r = walkingFootprint(spec);
  // The knees, bent forward of the footprint while walking.
  if (spec.knee_depth <= 0.0) return makeAssembly({{r.center, r.sx, r.sy, spec.height}});
  const PrismPart knees{compose(r.center, {r.sx / 2.0 + spec.knee_depth / 2.0, 0.0, 0.0}),
                        spec.knee_depth, spec.knee_width, spec.knee_height};
  return makeAssembly({{r.center, r.sx, r.sy, spec.height}, knees});
}

PrismPart objectPrismAt(const Scene& scene, const Pose2& object) {
  return {object, scene.object_sx, scene.object_sy, scene.object_sz};
}

}  // namespace pivot
