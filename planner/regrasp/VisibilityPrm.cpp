#include "regrasp/VisibilityPrm.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "regrasp/PassageGaps.h"

namespace pivot {

namespace {

const RoadmapRef kObject{RoadmapRef::Kind::Object, 0};

// Critical configurations closer than this to an existing one add nothing new.
constexpr double kCriticalMergeM = 0.05;
constexpr double kCriticalMergeRad = 0.1;
// A crossing whose middle is this close to a known crossing's, heading alike, covers nothing new.
constexpr double kCrossingMergeM = 0.3;
constexpr double kCrossingMergeRad = 0.3;

}  // namespace

VisibilityPrm::VisibilityPrm(const Scene& scene, const CollisionWorld& world,
                             const MotionValidator& validator, const ReedsSheppSteering& steering,
                             const RegraspSettings& settings, Trace* trace)
    : scene_(&scene),
      world_(&world),
      validator_(&validator),
      steering_(&steering),
      settings_(&settings),
      trace_(trace),
      box_(objectAssembly(scene)),
      sampler_(scene, world, objectAssembly(scene)),
      grid_(1.0) {
  for (std::size_t g = 0; g < scene.grasps.size(); ++g)
    heldByGrasp_.push_back(transferAssembly(scene, static_cast<int>(g)));
  if (settings.uses(Addition::GapCrossings)) findGaps();
}

void VisibilityPrm::findGaps() {
  // Gaps between obstacles (or an obstacle and the bounds) that the box could fit through are
  // the narrow passages of the scene: each is tried as a crossing, across the gap, before any
  // random sample, so no seed misses one.
  const double fit = std::min(scene_->object_sx, scene_->object_sy);
  const double widest = 2.0 * std::max(scene_->object_sx, scene_->object_sy);
  gaps_ = passageGaps(world_->footprintIndex(), fit, widest);
}

int VisibilityPrm::addNode(const Pose2& q, NodeKind kind) {
  const int id = roadmap_.addNode(q, kind);
  grid_.insert(id, q.x, q.y);
  if (kind == NodeKind::Guard || kind == NodeKind::Start || kind == NodeKind::Goal)
    guards_.push_back(id);
  if (kind == NodeKind::Critical) critical_.push_back(id);
  if (kind == NodeKind::Guard || kind == NodeKind::Connector) ++visibilityNodes_;
  if (trace_) trace_->node(kObject, id, q, kind);
  return id;
}

void VisibilityPrm::addEdge(int a, int b, const PlanarPath& path) {
  const int e = roadmap_.addEdge(a, b, path.length(), path.word());
  if (trace_) trace_->edge(kObject, e, a, b, path.word(), path.length());
  addCriticalNodes(a, b, path);
}

bool VisibilityPrm::sees(const Pose2& from, const Pose2& to, PlanarPath* path) const {
  PlanarPath p = steering_->path(from, to);
  if (!validator_->validate(box_, p)) return false;
  if (path) *path = std::move(p);
  return true;
}

void VisibilityPrm::addCriticalNodes(int a, int b, const PlanarPath& path) {
  // Where the robot holding the box with some grasp collides along the edge, the ends of the
  // free stretches are where it would have to let go or take hold.
  std::vector<double> cuts;
  for (const Assembly& held : heldByGrasp_) {
    const auto free = validator_->freeIntervals(held, path, settings_->critical_resolution);
    if (free.size() == 1 && free[0].begin == 0.0 && free[0].end >= path.length()) continue;
    for (const PathInterval& i : free) {
      if (i.begin > 0.0) cuts.push_back(i.begin);
      if (i.end < path.length()) cuts.push_back(i.end);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<int> near;
  for (double s : cuts) {
    const Pose2 q = path.at(s);
    grid_.near(q.x, q.y, kCriticalMergeM, near);
    bool known = false;
    for (int n : near) {
      const Pose2& p = roadmap_.node(n).q;
      known = known ||
              (planarDistance(p, q) < kCriticalMergeM && angleDistance(p, q) < kCriticalMergeRad);
    }
    if (known) continue;
    const int c = addNode(q, NodeKind::Critical);
    // The critical node lies on the edge: link it to both ends when steering allows.
    PlanarPath piece;
    if (sees(roadmap_.node(a).q, q, &piece)) {
      const int e = roadmap_.addEdge(a, c, piece.length(), piece.word());
      if (trace_) trace_->edge(kObject, e, a, c, piece.word(), piece.length());
    }
    if (sees(q, roadmap_.node(b).q, &piece)) {
      const int e = roadmap_.addEdge(c, b, piece.length(), piece.word());
      if (trace_) trace_->edge(kObject, e, c, b, piece.word(), piece.length());
    }
  }
}

const char* VisibilityPrm::stopReason() const {
  if (failures_ >= settings_->visibility_stop) return "rule";
  if (settings_->uses(Addition::VisibilityCap) &&
      visibilityNodes_ >= settings_->visibility_max_nodes)
    return "node cap";
  return nullptr;
}

bool VisibilityPrm::finished() const {
  return stopReason() != nullptr;
}

std::vector<int> VisibilityPrm::nearest(const Pose2& q, double radius, std::size_t count) const {
  std::vector<int> near;
  grid_.near(q.x, q.y, radius, near);
  std::vector<std::pair<double, int>> scored;
  for (int n : near) {
    const Pose2& p = roadmap_.node(n).q;
    if (planarDistance(p, q) > radius) continue;
    scored.push_back({steering_->distance(q, p), n});
  }
  std::sort(scored.begin(), scored.end());
  std::vector<int> out;
  for (std::size_t i = 0; i < scored.size() && i < count; ++i) out.push_back(scored[i].second);
  return out;
}

Pose2 VisibilityPrm::centred(const Pose2& q) const {
  // Slide sideways (across the heading) to where the box is farthest from everything: the
  // middle of a slot, where a straight crossing has the most room.
  Pose2 best = q;
  double clearance = world_->distance(box_, q);
  for (double step = 0.04; step >= 0.005; step /= 2.0) {
    for (bool improved = true; improved;) {
      improved = false;
      for (double side : {-step, step}) {
        const Pose2 p = compose(best, {0.0, side, 0.0});
        const double d = world_->distance(box_, p);
        if (d > clearance) {
          clearance = d;
          best = p;
          improved = true;
        }
      }
    }
  }
  return best;
}

bool VisibilityPrm::knownCrossing(const Pose2& q) const {
  const bool turned = settings_->uses(Addition::TurnedCrossings);
  for (const Pose2& p : crossings_) {
    if (planarDistance(p, q) > kCrossingMergeM) continue;
    const double turn = std::abs(wrapAngle(p.yaw - q.yaw));
    if (turn < kCrossingMergeRad || (turned && std::numbers::pi - turn < kCrossingMergeRad))
      return true;
  }
  return false;
}

VisibilityPrm::Crossing VisibilityPrm::crossPassage(const Pose2& sample, bool asDiffusion) {
  // A narrow place is crossed along its axis: straight through, from just outside on one side
  // to just outside on the other. Random samples almost never line up like that. The sample's
  // heading follows the nearest obstacle; the passage may run along it or across it.
  for (double turn : {0.0, std::numbers::pi / 2.0}) {
    const Pose2 q = centred({sample.x, sample.y, wrapAngle(sample.yaw + turn)});
    for (double d : {0.9, 0.6}) {
      const Pose2 back = compose(q, {-d, 0.0, 0.0});
      const Pose2 ahead = compose(q, {d, 0.0, 0.0});
      PlanarPath in, out;
      if (!sees(back, q, &in) || !sees(q, ahead, &out)) continue;
      if (!asDiffusion && knownCrossing(q)) return Crossing::Known;
      addCrossing(back, q, ahead, in, out, asDiffusion);
      if (!asDiffusion) crossings_.push_back(q);
      if (!settings_->uses(Addition::TurnedCrossings)) return Crossing::Added;
      // The box turned round stands where it stood, but the robot holds it from the other
      // side: a crossing each way lets the search choose the side without a U-turn.
      const auto turned = [](const Pose2& p) {
        return Pose2{p.x, p.y, wrapAngle(p.yaw + std::numbers::pi)};
      };
      if (sees(turned(back), turned(q), &in) && sees(turned(q), turned(ahead), &out))
        addCrossing(turned(back), turned(q), turned(ahead), in, out, asDiffusion);
      return Crossing::Added;
    }
  }
  return Crossing::None;
}

void VisibilityPrm::addCrossing(const Pose2& back, const Pose2& q, const Pose2& ahead,
                                const PlanarPath& in, const PlanarPath& out, bool asDiffusion) {
  const int a = addNode(back, asDiffusion ? NodeKind::Diffusion : NodeKind::Guard);
  const int m = addNode(q, asDiffusion ? NodeKind::Diffusion : NodeKind::Connector);
  const int b = addNode(ahead, asDiffusion ? NodeKind::Diffusion : NodeKind::Guard);
  addEdge(a, m, in);
  addEdge(m, b, out);
}

bool VisibilityPrm::samplePassage(Rng& rng) {
  for (int i = 0; i < 20; ++i) {
    if (auto q = sampler_.narrow(rng)) return crossPassage(*q, true) == Crossing::Added;
  }
  return false;
}

bool VisibilityPrm::step(Rng& rng) {
  if (finished()) return false;
  if (nextGap_ < gaps_.size()) {
    crossPassage(gaps_[nextGap_++], false);
    return !finished();
  }
  const bool narrowSampling = settings_->uses(Addition::NarrowSampling);
  std::optional<Pose2> sample;
  if (narrowSampling && rng.uniform() < 0.5) {
    for (int i = 0; i < 20 && !sample; ++i) sample = sampler_.narrow(rng);
    if (sample && settings_->uses(Addition::PassageCrossings)) {
      // A crossing is new guards; one already known is a sample that added none.
      const Crossing crossing = crossPassage(*sample, false);
      if (crossing != Crossing::None) {
        failures_ = crossing == Crossing::Added ? 0 : failures_ + 1;
        return !finished();
      }
    }
  }
  if (!sample) sample = sampler_.sample(rng, 50, narrowSampling);
  if (!sample) {
    ++failures_;
    return !finished();
  }
  const Pose2 q = *sample;
  // One visible guard per component is enough to decide; nearest guards first.
  const bool nearGuards = settings_->uses(Addition::NearGuards);
  std::vector<std::pair<double, int>> candidates;
  for (int g : guards_) {
    const Pose2& p = roadmap_.node(g).q;
    if (!nearGuards || planarDistance(p, q) <= settings_->visibility_radius)
      candidates.push_back({steering_->distance(q, p), g});
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<std::pair<int, PlanarPath>> seen;  // guard, path from q
  std::vector<int> components;
  for (const auto& [d, g] : candidates) {
    const int comp = roadmap_.component(g);
    if (std::find(components.begin(), components.end(), comp) != components.end()) continue;
    PlanarPath path;
    if (!sees(q, roadmap_.node(g).q, &path)) continue;
    components.push_back(comp);
    seen.push_back({g, std::move(path)});
  }
  if (seen.empty()) {
    addNode(q, NodeKind::Guard);
    failures_ = 0;
  } else if (seen.size() >= 2) {
    const int c = addNode(q, NodeKind::Connector);
    for (const auto& [g, path] : seen) addEdge(c, g, path);
    ++failures_;
  } else {
    ++failures_;
  }
  return !finished();
}

}  // namespace pivot
