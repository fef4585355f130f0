#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "plan/Plan.h"
#include "scene/Scene.h"

namespace pivot::test {

// A transfer of the box along a straight line with heading 0, holding it by `grasp`.
inline PlanSegment straightTransfer(const Scene& scene, int grasp, const Pose2& from,
                                    const Pose2& to) {
  PlanSegment seg;
  seg.type = PlanSegment::Type::Transfer;
  seg.grasp = grasp;
  const int n = static_cast<int>(std::ceil(planarDistance(from, to) / 0.01));
  for (int k = 0; k <= n; ++k) {
    const Pose2 object = interpolateLinear(from, to, static_cast<double>(k) / n);
    seg.samples.push_back(
        {object, robotPoseForGrasp(scene, object, grasp), edgePoseForGrasp(scene, object, grasp)});
  }
  return seg;
}

// A walk through robot waypoints, each leg interpolated linearly in small steps.
inline PlanSegment walk(const Pose2& box, int from, int to, const std::vector<Pose2>& waypoints) {
  PlanSegment seg;
  seg.type = PlanSegment::Type::Transit;
  seg.from_grasp = from;
  seg.to_grasp = to;
  seg.samples.push_back({box, waypoints.front(), std::nullopt});
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Pose2 &a = waypoints[i - 1], &b = waypoints[i];
    const int n = std::max(
        1, static_cast<int>(std::ceil(std::max(planarDistance(a, b), angleDistance(a, b)) / 0.01)));
    for (int k = 1; k <= n; ++k)
      seg.samples.push_back(
          {box, interpolateLinear(a, b, static_cast<double>(k) / n), std::nullopt});
  }
  return seg;
}

// Box from (2, 2) to (3, 2) held on its -x face, the robot walks round to the +x face, then
// pulls the box on to the goal (4, 2).
inline Plan handMadePlan(const Scene& scene) {
  const Pose2 mid{3.0, 2.0, 0.0};
  Plan plan;
  plan.scene = scene.name;
  plan.status = PlanStatus::Solved;
  plan.turning_radius = scene.planner.turning_radius;
  plan.segments.push_back(straightTransfer(scene, 2, scene.start, mid));
  const Pose2 west = robotPoseForGrasp(scene, mid, 2), east = robotPoseForGrasp(scene, mid, 0);
  const double pi = std::numbers::pi;
  plan.segments.push_back(walk(mid, 2, 0,
                               {west,
                                {2.1, 2.0, 0.0},
                                {2.1, 3.0, 0.0},
                                {3.9, 3.0, 0.0},
                                {3.9, 3.0, pi},
                                {3.9, 2.0, pi},
                                east}));
  plan.segments.push_back(straightTransfer(scene, 0, mid, scene.goal));
  return plan;
}

}  // namespace pivot::test
