#pragma once

#include "geometry/PlanarPath.h"
#include "plan/Plan.h"
#include "regrasp/MultiplexedRoadmaps.h"
#include "scene/Scene.h"

namespace pivot {

/// Largest sample spacing of a plan, per the pivot-plan/1 format.
inline constexpr double kSampleStepM = 0.02;
inline constexpr double kSampleStepRad = 0.02;

/// Samples a transfer: the grasp's edge frame following `edgePath`, box and robot attached.
PlanSegment sampleTransfer(const Scene& scene, int grasp, const PlanarPath& edgePath);
/// Samples a transit: the robot following `walk` from grasp `from` to `to`, the box at `box`.
PlanSegment sampleTransit(const Pose2& box, int from, int to, const PlanarPath& walk);

/// The plan's segments for a path through the multiplexed roadmaps.
std::vector<PlanSegment> extractSegments(const Scene& scene, const MultiplexedRoadmaps& roadmaps,
                                         const MultiplexedPath& path);

}  // namespace pivot
