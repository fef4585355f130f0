#include "collision/MotionValidator.h"

#include <algorithm>

namespace pivot {

MotionValidator::MotionValidator(const CollisionWorld& world, double clearance)
    : world_(&world), clearance_(clearance) {}

MotionValidator::Advance MotionValidator::advanceFree(const Assembly& a, const PlanarPath& path,
                                                      double s, const PrismPart* also) const {
  const double length = path.length();
  Advance result;
  result.reached = s;
  for (;;) {
    const double d = world_->distance(a, path.at(s), also);
    if (d < 2.0 * clearance_) return result;
    result.started = true;
    if (s >= length) {
      result.complete = true;
      return result;
    }
    const std::size_t piece = path.pieceAt(s);
    const SpeedBound bound = path.speedBound(piece);
    const double speed = bound.linear + a.radius * bound.angular;
    // Moving `step` keeps every body point within d - clearance of where it was.
    const double step = speed > 0.0 ? (d - clearance_) / speed : length;
    // The next piece may move faster: stop at this piece's end and measure again there.
    s = std::min(s + step, path.pieceEnd(piece));
    result.reached = s;  // certified by the step just taken
  }
}

bool MotionValidator::validate(const Assembly& a, const PlanarPath& path, const PrismPart* also,
                               double* contact) const {
  const Advance r = advanceFree(a, path, 0.0, also);
  if (r.complete) return true;
  if (contact) *contact = r.reached;
  return false;
}

std::vector<PathInterval> MotionValidator::freeIntervals(const Assembly& a, const PlanarPath& path,
                                                         double resolution,
                                                         const PrismPart* also) const {
  std::vector<PathInterval> intervals;
  const double length = path.length();
  double s = 0.0;
  for (;;) {
    const Advance r = advanceFree(a, path, s, also);
    if (r.started) intervals.push_back({s, r.reached});
    if (r.complete || s >= length) return intervals;
    // Step through the blocked stretch until the path comes out of it.
    s = std::min(std::max(r.reached, s) + resolution, length);
  }
}

}  // namespace pivot
