#pragma once

#include <optional>
#include <vector>

#include "collision/Assembly.h"
#include "collision/MotionValidator.h"
#include "geometry/Random.h"
#include "scene/Scene.h"
#include "steering/ReedsShepp.h"

namespace pivot {

/// RRT-Connect for one grasp: a transfer of the held box between two box poses, as a chain of
/// Reeds-Shepp moves of the grasp's supporting edge, each free for robot + arms + box. The
/// roadmaps seldom hold the long ways round that turn the robot and its box about, which is what
/// saves a regrasp where the robot has to change sides of the box between two narrow places.
class TransferConnect {
 public:
  TransferConnect(const Scene& scene, const MotionValidator& validator,
                  const ReedsSheppSteering& steering, int grasp);

  /// A chain of box poses from `from` to `to` (both included). Link i, from boxes[i] to
  /// boxes[i + 1], is free along the Reeds-Shepp path of the supporting edge steered from
  /// boxes[i] when forward[i], else steered from boxes[i + 1] (the path is not always the same
  /// both ways).
  struct Chain {
    std::vector<Pose2> boxes;
    std::vector<char> forward;
  };
  /// The chain, or nothing after `iterations` extensions. Random targets are drawn within
  /// `margin` of the rectangle spanned by the two poses (and inside the bounds).
  std::optional<Chain> connect(const Pose2& from, const Pose2& to, Rng& rng, int iterations,
                               double margin) const;

 private:
  struct Tree {
    std::vector<Pose2> edges;  ///< supporting-edge poses
    std::vector<int> parent;
  };
  /// Grows `tree` from its node nearest to `target` towards it by at most `step` (the whole way
  /// when step <= 0), up to the first contact; returns the new node, or -1 when blocked at once.
  /// `*reached`: the new node is `target`.
  int extend(Tree& tree, const Pose2& target, double step, bool* reached) const;

  /// Replaces runs of links by single free moves where it can.
  void shorten(std::vector<Pose2>& edges, std::vector<char>& forward) const;

  const Scene* scene_;
  const MotionValidator* validator_;
  const ReedsSheppSteering* steering_;
  int grasp_;
  Assembly held_;  ///< in the supporting edge's frame
};

}  // namespace pivot
