#pragma once

#include <optional>
#include <vector>

#include "collision/Assembly.h"
#include "collision/CollisionWorld.h"
#include "geometry/Random.h"
#include "scene/Scene.h"

namespace pivot {

/// Draws collision-free planar configurations of one body (the box, or the robot walking) for
/// the roadmaps. Uniform samples cover open space; narrow passages (a box-only slot, a door) are
/// tiny in SE(2), so half the samples come from a bridge test (two colliding configurations whose
/// midpoint is free) with the heading aligned to the nearest obstacle, the way a passage between
/// walls has to be crossed.
class ConfigurationSampler {
 public:
  ConfigurationSampler(const Scene& scene, const CollisionWorld& world, Assembly body);

  /// Anywhere in the bounds, any heading; may collide.
  Pose2 uniform(Rng& rng) const;
  /// A free configuration, or nothing. With `bridges`, half the calls first try up to
  /// 10 * `tries` bridge tests (narrow()); then up to `tries` uniform draws.
  std::optional<Pose2> sample(Rng& rng, int tries = 50, bool bridges = true) const;
  /// A free configuration in a narrow place (bridge test), or nothing.
  std::optional<Pose2> narrow(Rng& rng) const;
  /// Heading of the footprint edge nearest to (x, y), plus a random multiple of pi/2 and a little
  /// noise.
  double alignedYaw(Rng& rng, double x, double y) const;

  const Assembly& body() const { return body_; }

 private:
  const Scene* scene_;
  const CollisionWorld* world_;
  Assembly body_;
};

}  // namespace pivot
