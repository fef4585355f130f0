#pragma once

#include <optional>

#include "collision/Assembly.h"
#include "collision/MotionValidator.h"
#include "geometry/PlanarPath.h"
#include "scene/Scene.h"
#include "steering/WalkingSteering.h"

namespace pivot {

/// The short walk of a regrasp: from grasp `from` of the box standing at `q` (its prism `box`),
/// step back to a ring where the robot can turn on the spot, walk round it facing the box (the
/// short way first, then the long way) and step in to grasp `to`. Nothing when both ways are
/// blocked.
std::optional<PlanarPath> walkRoundBox(const Scene& scene, const MotionValidator& validator,
                                       const WalkingSteering& walking, const Pose2& q, int from,
                                       int to, const PrismPart& box);

}  // namespace pivot
