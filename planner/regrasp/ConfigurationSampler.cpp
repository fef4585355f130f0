#include "regrasp/ConfigurationSampler.h"

#include <algorithm>
#include <cmath>

namespace pivot {

namespace {

// Bridge attempts per uniform attempt in sample(): bridge tests are about as cheap (at most
// three collision checks) but succeed far less often.
constexpr int kBridgeAttemptsPerTry = 10;

}  // namespace

ConfigurationSampler::ConfigurationSampler(const Scene& scene, const CollisionWorld& world,
                                           Assembly body)
    : scene_(&scene), world_(&world), body_(std::move(body)) {}

Pose2 ConfigurationSampler::uniform(Rng& rng) const {
  const Bounds& b = scene_->bounds;
  const double x = rng.uniform(b.xmin, b.xmax);
  const double y = rng.uniform(b.ymin, b.ymax);
  return {x, y, rng.angle()};
}

double ConfigurationSampler::alignedYaw(Rng& rng, double x, double y) const {
  // Walls run along their outlines: the nearest edge of any footprint gives the heading.
  const FootprintIndex& index = world_->footprintIndex();
  const NearestEdge nearest = index.nearestEdge(x, y);
  double yaw = 0.0;
  if (nearest.edge >= 0) {
    const FootprintEdge& e = index.edges()[static_cast<std::size_t>(nearest.edge)];
    yaw = std::atan2(e.b[1] - e.a[1], e.b[0] - e.a[0]);
  }
  const double quarter = std::numbers::pi / 2.0;
  return wrapAngle(yaw + quarter * static_cast<double>(rng.below(4)) + 0.02 * rng.normal());
}

std::optional<Pose2> ConfigurationSampler::narrow(Rng& rng) const {
  Pose2 a = uniform(rng);
  a.yaw = alignedYaw(rng, a.x, a.y);
  if (!world_->collides(body_, a)) return std::nullopt;
  // The second end at about a body's size away: the bridge spans a gap the body barely fits.
  const double sigma = std::max(0.1, body_.radius);
  const Pose2 b{a.x + sigma * rng.normal(), a.y + sigma * rng.normal(), a.yaw};
  if (!world_->collides(body_, b)) return std::nullopt;
  const Pose2 mid{(a.x + b.x) / 2.0, (a.y + b.y) / 2.0, a.yaw};
  if (!scene_->bounds.contains(mid.x, mid.y) || world_->collides(body_, mid)) return std::nullopt;
  return mid;
}

std::optional<Pose2> ConfigurationSampler::sample(Rng& rng, int tries, bool bridges) const {
  // A bridge test succeeds a few times in a thousand, a uniform draw most of the time: mixing
  // them attempt by attempt would return almost only uniform samples. So half the calls are
  // bridge calls, with many more (cheap) attempts; when no bridge is found they fall back to
  // uniform draws, so open scenes still get samples.
  if (bridges && rng.uniform() < 0.5) {
    for (int i = 0; i < tries * kBridgeAttemptsPerTry; ++i)
      if (auto q = narrow(rng)) return q;
  }
  for (int i = 0; i < tries; ++i) {
    const Pose2 q = uniform(rng);
    if (!world_->collides(body_, q)) return q;
  }
  return std::nullopt;
}

}  // namespace pivot
