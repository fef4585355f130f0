#pragma once

#include <string>

#include "collision/CollisionWorld.h"
#include "scene/Scene.h"

namespace pivot {

/// A cheap proof that the box cannot reach the goal: whatever its heading, the box contains the
/// disc inscribed in its footprint, so if that disc's centre cannot travel from start to goal
/// the box cannot either. Floor cells are marked passable whenever the disc could be free
/// somewhere in them (an over-approximation), so "no passage" is a proof, never a guess.
struct ReachabilityResult {
  bool provenUnreachable = false;
  std::string reason;
};

ReachabilityResult checkBoxReachability(const Scene& scene, const CollisionWorld& world,
                                        double cell = 0.05);

}  // namespace pivot
