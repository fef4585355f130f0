#pragma once

#include <cstddef>
#include <functional>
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

/// The floor is cut into cells of `cell` m, or coarser where the bounds would need more than
/// kMaxReachabilityCells of them, so memory follows the cells, not the bounds. No proof is tried
/// when the cells get too coarse for one, and none is given when `stop` (asked every few
/// thousand cells: past a deadline, cancelled) says so first.
ReachabilityResult checkBoxReachability(const Scene& scene, const CollisionWorld& world,
                                        const std::function<bool()>& stop = {}, double cell = 0.05);

/// At most this many cells (one byte each, twice): 64 MiB.
inline constexpr std::size_t kMaxReachabilityCells = std::size_t{32} << 20;

}  // namespace pivot
