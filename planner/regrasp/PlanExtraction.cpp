#include "regrasp/PlanExtraction.h"

#include <algorithm>
#include <cmath>

namespace pivot {

namespace {

// Parameter values along `path` at which every listed frame (at distance `reach` or less from
// the path's frame) moves at most kSampleStepM and turns at most kSampleStepRad between samples.
std::vector<double> sampleParameters(const PlanarPath& path, double reach) {
  std::vector<double> s{0.0};
  for (std::size_t i = 0; i < path.pieces().size(); ++i) {
    const SpeedBound b = path.speedBound(i);
    const double speed = b.linear + reach * b.angular;
    double step = path.pieces()[i].length;
    if (speed > 0.0) step = std::min(step, 0.95 * kSampleStepM / speed);
    if (b.angular > 0.0) step = std::min(step, 0.95 * kSampleStepRad / b.angular);
    const double begin = s.back(), end = path.pieceEnd(i);
    const int n = std::max(1, static_cast<int>(std::ceil((end - begin) / step)));
    for (int k = 1; k <= n; ++k) s.push_back(k == n ? end : begin + (end - begin) * k / n);
  }
  return s;
}

}  // namespace

PlanSegment sampleTransfer(const Scene& scene, int grasp, const PlanarPath& edgePath) {
  PlanSegment seg;
  seg.type = PlanSegment::Type::Transfer;
  seg.grasp = grasp;
  // The robot's centre and the box's far corners are the points farthest from the edge frame.
  const Pose2 edgeInObject =
      compose(scene.grasps[static_cast<std::size_t>(grasp)], edgeInRobotFrame(scene.robot));
  const Pose2 objectInEdge = inverse(edgeInObject);
  const double reach = std::max(std::hypot(objectInEdge.x, objectInEdge.y) +
                                    std::hypot(scene.object_sx, scene.object_sy) / 2.0,
                                edgeInRobotFrame(scene.robot).x);
  for (double s : sampleParameters(edgePath, reach)) {
    const Pose2 edge = edgePath.at(s);
    const Pose2 object = objectPoseFromEdge(scene, edge, grasp);
    seg.samples.push_back({object, robotPoseForGrasp(scene, object, grasp), edge});
  }
  return seg;
}

PlanSegment sampleTransit(const Pose2& box, int from, int to, const PlanarPath& walk) {
  PlanSegment seg;
  seg.type = PlanSegment::Type::Transit;
  seg.from_grasp = from;
  seg.to_grasp = to;
  for (double s : sampleParameters(walk, 0.0))
    seg.samples.push_back({box, walk.at(s), std::nullopt});
  return seg;
}

std::vector<PlanSegment> extractSegments(const Scene& scene, const MultiplexedRoadmaps& roadmaps,
                                         const MultiplexedPath& path) {
  std::vector<PlanSegment> segments;
  std::size_t i = 0;
  const std::size_t n = path.nodes.size();
  while (i < n) {
    // A run of nodes of one grasp is one transfer.
    std::size_t j = i;
    const int g = path.nodes[i].grasp;
    PlanarPath edgePath(
        edgePoseForGrasp(scene, roadmaps.graspRoadmap(g).node(path.nodes[i].node).q, g),
        scene.planner.turning_radius);
    while (j + 1 < n && path.nodes[j + 1].grasp == g) {
      edgePath.appendPath(roadmaps.transferPath(g, path.nodes[j].node, path.nodes[j + 1].node));
      ++j;
    }
    if (j > i) segments.push_back(sampleTransfer(scene, g, edgePath));
    if (j + 1 < n) {
      const GraspNode& a = path.nodes[j];
      const GraspNode& b = path.nodes[j + 1];
      const Pose2 box = roadmaps.graspRoadmap(a.grasp).node(a.node).q;
      const PlanarPath* walk = roadmaps.walkBetween(a, b);
      // Links are stored in the direction they were made; walk a reversed one backwards.
      PlanarPath forward;
      if (walk && planarDistance(walk->start(), robotPoseForGrasp(scene, box, a.grasp)) < 1e-9)
        forward = *walk;
      else if (walk)
        forward = walk->reversed();
      segments.push_back(sampleTransit(box, a.grasp, b.grasp, forward));
    }
    i = j + 1;
  }
  return segments;
}

}  // namespace pivot
