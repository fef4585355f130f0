#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/PlanarPath.h"
#include "geometry/Pose2.h"

namespace pivot {

/// A shortest Reeds-Shepp path: at most five pieces of arcs (turning radius rho) and straight
/// lines, each driven forward or backward. Lengths are in meters. Pieces of zero length are left
/// out, and alike pieces either side of one are merged (L- 0 R L- is one L-).
struct ReedsSheppWord {
  std::array<PathPiece::Kind, 5> kinds{};
  std::array<double, 5> lengths{};  ///< signed: positive forward, negative backward
  int count = 0;
  double length = 0.0;  ///< total, sum of |lengths|

  /// For example "L+S+R-".
  std::string text() const;
};

/// Exact shortest paths for a car of turning radius rho that drives forward and backward
/// (Reeds & Shepp 1990, all 48 path types of their families).
class ReedsSheppSteering {
 public:
  explicit ReedsSheppSteering(double radius);

  double radius() const { return radius_; }
  /// Length of the shortest path from a to b; the fast query the roadmaps use.
  double distance(const Pose2& a, const Pose2& b) const;
  /// The shortest path's pieces and lengths.
  ReedsSheppWord word(const Pose2& a, const Pose2& b) const;
  /// The shortest path as a PlanarPath that can be interpolated and validated.
  PlanarPath path(const Pose2& a, const Pose2& b) const;

 private:
  friend struct ReedsSheppInspector;  // tests: see every candidate to tell ties apart

  /// Every valid candidate path of the families, unpruned, in meters (for tests).
  std::vector<ReedsSheppWord> candidates(const Pose2& a, const Pose2& b) const;

  double radius_;
};

}  // namespace pivot
