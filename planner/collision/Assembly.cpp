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

// HRP-2's hand and wrist beside a face it holds: 0.12 m along the face from its edge, 0.10 m
// out from it (the palm's pad, the wrist and the gripper).
constexpr double kHandDepth = 0.12;
constexpr double kHandWidth = 0.10;
// HRP-2's knees while it walks: up to 0.08 m ahead of its footprint, over 0.32 m across, below
// 0.6 m.
constexpr double kKneeDepth = 0.08;
constexpr double kKneeWidth = 0.32;
constexpr double kKneeHeight = 0.6;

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
  const double near = edgeInRobotFrame(scene.robot).x;
  std::array<PrismPart, 2> hands;
  for (int side = 0; side < 2; ++side) {
    const double y = (side == 0 ? 1.0 : -1.0) * (faceWidth / 2.0 + kHandWidth / 2.0);
    hands[static_cast<std::size_t>(side)] = {compose(robot, {near + kHandDepth / 2.0, y, 0.0}),
                                             kHandDepth, kHandWidth, scene.robot.height};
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
  const Rect r = walkingFootprint(scene.robot);
  // The knees, bent forward of the footprint while walking.
  const PrismPart knees{compose(r.center, {r.sx / 2.0 + kKneeDepth / 2.0, 0.0, 0.0}), kKneeDepth,
                        kKneeWidth, kKneeHeight};
  return makeAssembly({{r.center, r.sx, r.sy, scene.robot.height}, knees});
}

PrismPart objectPrismAt(const Scene& scene, const Pose2& object) {
  return {object, scene.object_sx, scene.object_sy, scene.object_sz};
}

}  // namespace pivot
