#pragma once

#include <vector>

#include "collision/Assembly.h"
#include "collision/CollisionWorld.h"
#include "geometry/PlanarPath.h"

namespace pivot {

/// A stretch [begin, end] of a path's parameter.
struct PathInterval {
  double begin = 0.0;
  double end = 0.0;
};

/// Certified validation of motions by conservative advancement: at a configuration at distance
/// d from every obstacle, no body point can reach one before the frame has travelled
/// (d - clearance) / (linear + radius * angular) along the path, so that is the next step. A
/// motion is accepted only when the whole of it keeps at least `clearance` from every obstacle:
/// thin walls cannot be tunnelled through, whatever their thickness. Where the distance falls
/// below twice the clearance the motion counts as blocked, so steps never shrink below
/// clearance / speed.
class MotionValidator {
 public:
  explicit MotionValidator(const CollisionWorld& world, double clearance = 1e-3);

  double clearance() const { return clearance_; }

  /// True when `a`, attached to the frame moving along `path`, stays clear of the obstacles
  /// (and of `also`, if given) for the whole path. On failure, `*contact` (if given) receives a
  /// path parameter where the clearance is lost.
  bool validate(const Assembly& a, const PlanarPath& path, const PrismPart* also = nullptr,
                double* contact = nullptr) const;

  /// The stretches of the path that are certified free, in order. Inside obstacles the search
  /// steps by `resolution` to find where the path comes out again.
  std::vector<PathInterval> freeIntervals(const Assembly& a, const PlanarPath& path,
                                          double resolution, const PrismPart* also = nullptr) const;

 private:
  struct Advance {
    double reached = 0.0;   // the motion is certified free from the start point to here
    bool complete = false;  // reached the path's end
    bool started = false;   // the start point itself was clear
  };
  // From s, advances while the motion stays certified free.
  Advance advanceFree(const Assembly& a, const PlanarPath& path, double s,
                      const PrismPart* also) const;

  const CollisionWorld* world_;
  double clearance_;
};

}  // namespace pivot
