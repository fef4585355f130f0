#include "regrasp/WalkRoadmap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace pivot {

namespace {

// Length of path parameter each sweep disc covers: shorter gives tighter discs, so fewer
// edges count as near the box, at the price of more discs per edge.
constexpr double kSweepChunk = 0.5;
// Extra room kept between a sweep disc and the box before an edge is trusted unchecked.
constexpr double kBoxMargin = 0.01;
// Step of the straight rays that look for room beside narrow places, m.
constexpr double kRayStep = 0.05;
// Spacing of the collision checks that reject blocked paths before certified validation, m.
constexpr double kProbeStep = 0.1;
// Margin added to the clearance the robot needs to turn in place.
constexpr double kRoomMargin = 0.02;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Distance from a point to a rectangle (centre pose, half sizes); 0 inside.
double pointRectDistance(double x, double y, const Pose2& c, double hx, double hy) {
  const Pose2 local = relative(c, {x, y, 0.0});
  const double dx = std::max(std::abs(local.x) - hx, 0.0);
  const double dy = std::max(std::abs(local.y) - hy, 0.0);
  return std::hypot(dx, dy);
}

// The search's nodes are the roadmap's, then these four, placed after them.
enum Virtual : int { kStart, kStartOut, kGoalIn, kGoal, kVirtualCount };

// How the search reached a node.
enum class Link : std::uint8_t {
  None,
  Edge,   // a roadmap edge: index = 2 * edge id + direction
  Local,  // a path made for this query: index into its list once validated, -1 before
};

struct Entry {
  double f = 0.0;
  double g = 0.0;  // cost from the start through this link
  int node = -1;
  int parent = -1;
  Link link = Link::None;
  int index = -1;
  bool checked = false;  // the link is known to be free of the box
  std::uint64_t seq = 0;
};

// Smallest f first; ties by node index, then by push order: deterministic.
struct Later {
  bool operator()(const Entry& l, const Entry& r) const {
    if (l.f != r.f) return l.f > r.f;
    if (l.node != r.node) return l.node > r.node;
    return l.seq > r.seq;
  }
};

struct Parent {
  int node = -1;
  Link link = Link::None;
  int index = -1;
};

}  // namespace

WalkRoadmap::WalkRoadmap(const Scene& scene, const CollisionWorld& world,
                         const MotionValidator& validator, const WalkingSteering& steering,
                         WalkRoadmapSettings settings)
    : scene_(&scene),
      world_(&world),
      validator_(&validator),
      steering_(&steering),
      settings_(settings),
      walker_(walkingAssembly(scene)),
      sampler_(scene, world, walker_) {
  // Every obstacle point is at least half the depth plus the clearance from the centre, so
  // with this clearance the footprint's circumcircle is free.
  const Rect r = walkingFootprint(scene.robot);
  room_ = walker_.radius - std::min(r.sx, r.sy) / 2.0 + kRoomMargin;
}

const PlanarPath& WalkRoadmap::edgePath(int edge, int from) const {
  const RoadmapEdge& e = roadmap_.edge(edge);
  return edgePaths_.at(static_cast<std::size_t>(edge))[e.a == from ? 0 : 1].path;
}

bool WalkRoadmap::certainlyBlocked(const PlanarPath& path, const PrismPart* box) const {
  // A collision check costs a third of a distance query; a blocked path found this way skips
  // the certified validation's many small steps near the obstacle.
  const int samples = static_cast<int>(path.length() / kProbeStep);
  for (int i = 1; i <= samples; ++i)
    if (world_->collides(walker_, path.at(path.length() * i / (samples + 1)), box)) return true;
  return false;
}

std::optional<PlanarPath> WalkRoadmap::walk(const Pose2& from, const Pose2& to,
                                            const PrismPart* box, bool fallback) const {
  PlanarPath path = steering_->path(from, to);
  if (!certainlyBlocked(path, box) && validator_->validate(walker_, path, box)) return path;
  const double d = planarDistance(from, to);
  // Below linear_max the steering path already was the linear one.
  if (fallback && d >= steering_->settings().linear_max && d < settings_.linear_fallback_max) {
    path = steering_->linearPath(from, to);
    if (!certainlyBlocked(path, box) && validator_->validate(walker_, path, box)) return path;
  }
  return std::nullopt;
}

std::vector<int> WalkRoadmap::nearest(const Pose2& q, int count, int exclude) const {
  std::vector<std::pair<double, int>> near;
  for (int i = 0; i < roadmap_.nodeCount(); ++i) {
    if (i == exclude) continue;
    const double d = planarDistance(q, roadmap_.node(i).q);
    if (d <= settings_.connect_radius) near.emplace_back(d, i);
  }
  const std::size_t keep = std::min(near.size(), static_cast<std::size_t>(std::max(count, 0)));
  std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(keep), near.end());
  std::vector<int> out;
  out.reserve(keep);
  for (std::size_t i = 0; i < keep; ++i) out.push_back(near[i].second);
  return out;
}

std::optional<Pose2> WalkRoadmap::rayToRoom(const Pose2& q, double sign,
                                            const PrismPart* box) const {
  const double c = sign * std::cos(q.yaw), s = sign * std::sin(q.yaw);
  // Shorter than linear_max, so the walking steering joins q and the pose by this very line.
  const int steps = static_cast<int>(std::ceil(steering_->settings().linear_max / kRayStep)) - 1;
  for (int i = 1; i <= steps; ++i) {
    const double t = kRayStep * i;
    const Pose2 p{q.x + t * c, q.y + t * s, q.yaw};
    if (!scene_->bounds.contains(p.x, p.y)) return std::nullopt;
    const double d = world_->distance(walker_, p, box);
    if (d < 2.0 * validator_->clearance()) return std::nullopt;
    if (d >= room_) return p;
  }
  return std::nullopt;
}

WalkRoadmap::DirectedPath WalkRoadmap::directed(PlanarPath path) const {
  // The frame moves at most one meter per unit of path parameter (lines and arcs exactly, a
  // linear piece slower since its length also charges turning), so over [s0, s1] it stays
  // within (s1 - s0) / 2 of the midpoint of its two ends, and every robot point within the
  // walker's radius more.
  DirectedPath d;
  const double length = path.length();
  const int chunks = std::max(1, static_cast<int>(std::ceil(length / kSweepChunk)));
  d.sweep.reserve(static_cast<std::size_t>(chunks));
  for (int i = 0; i < chunks; ++i) {
    const double s0 = length * i / chunks, s1 = length * (i + 1) / chunks;
    const Pose2 p0 = path.at(s0), p1 = path.at(s1);
    d.sweep.push_back({(p0.x + p1.x) / 2.0, (p0.y + p1.y) / 2.0, (s1 - s0) / 2.0 + walker_.radius});
  }
  d.path = std::move(path);
  return d;
}

bool WalkRoadmap::mayTouch(const DirectedPath& d, const PrismPart& box) const {
  const double margin = 2.0 * validator_->clearance() + kBoxMargin;
  for (const Disc& c : d.sweep)
    if (pointRectDistance(c.x, c.y, box.pose, box.sx / 2.0, box.sy / 2.0) <= c.r + margin)
      return true;
  return false;
}

bool WalkRoadmap::grow(Rng& rng, Trace* trace) {
  std::optional<Pose2> q;
  const bool queued = !pending_.empty();
  if (queued) {
    q = pending_.front();
    pending_.pop_front();
  } else {
    q = sampler_.sample(rng);
  }
  if (!q) return false;
  const int id = roadmap_.addNode(*q, NodeKind::Walk);
  const RoadmapRef ref{RoadmapRef::Kind::Walk};
  if (trace) trace->node(ref, id, *q, NodeKind::Walk);

  int sameLinks = 0;
  for (const int m : nearest(*q, settings_.neighbors, id)) {
    // Other components first: only a few links inside the node's own component.
    const bool same = roadmap_.sameComponent(id, m);
    if (same && sameLinks >= settings_.same_component_links) continue;
    const Pose2& qm = roadmap_.node(m).q;
    // An edge must be walkable both ways: the search uses it in either direction.
    std::optional<PlanarPath> there = walk(*q, qm, nullptr, true);
    if (!there) continue;
    std::optional<PlanarPath> back = walk(qm, *q, nullptr, true);
    if (!back) continue;
    const std::string word = there->word();
    const double length = there->length();
    const int e = roadmap_.addEdge(id, m, length, word);
    edgePaths_.push_back({directed(std::move(*there)), directed(std::move(*back))});
    if (same) ++sameLinks;
    if (trace) trace->edge(ref, e, id, m, word, length);
  }

  // A door is crossed facing through it, and a random pose just outside it seldom lines up
  // with one inside: queue the poses straight ahead and behind where the robot can turn.
  // Queued poses queue nothing, so this never runs away along a corridor.
  if (!queued && settings_.narrow_clearance > 0.0 &&
      world_->distance(walker_, *q) < settings_.narrow_clearance) {
    for (const double sign : {1.0, -1.0})
      if (std::optional<Pose2> p = rayToRoom(*q, sign, nullptr)) pending_.push_back(*p);
  }
  return true;
}

void WalkRoadmap::build(Rng& rng, Trace* trace) {
  int failures = 0;
  while (roadmap_.nodeCount() < settings_.nodes && failures < settings_.max_failures) {
    if (grow(rng, trace))
      failures = 0;
    else
      ++failures;
  }
}

std::optional<PlanarPath> WalkRoadmap::query(const Pose2& a, const Pose2& b,
                                             const PrismPart& box) const {
  // Same threshold as the validator: an end it would refuse needs no search.
  const double blocked = 2.0 * validator_->clearance();
  const double clearA = world_->distance(walker_, a, &box);
  const double clearB = world_->distance(walker_, b, &box);
  if (clearA < blocked || clearB < blocked) return std::nullopt;
  if (std::optional<PlanarPath> direct = walk(a, b, &box, false)) return direct;

  // Paths made for this query; the two straight steps at the ends come first.
  std::vector<PlanarPath> local;
  std::array<std::optional<Pose2>, kVirtualCount> pose{a, std::nullopt, std::nullopt, b};
  std::array<int, kVirtualCount> step{-1, -1, -1, -1};  // index in `local` of the fixed step
  // Grasp poses face the box closely: step back out of a, and into b, where there is room.
  if (clearA < room_) {
    if (std::optional<Pose2> out = rayToRoom(a, -1.0, &box)) {
      if (std::optional<PlanarPath> p = walk(a, *out, &box, false)) {
        pose[kStartOut] = out;
        step[kStartOut] = static_cast<int>(local.size());
        local.push_back(std::move(*p));
      }
    }
  }
  if (clearB < room_) {
    if (std::optional<Pose2> in = rayToRoom(b, -1.0, &box)) {
      if (std::optional<PlanarPath> p = walk(*in, b, &box, false)) {
        pose[kGoalIn] = in;
        step[kGoalIn] = static_cast<int>(local.size());
        local.push_back(std::move(*p));
      }
    }
  }

  std::array<std::vector<int>, kVirtualCount> near;
  for (int k = 0; k < kVirtualCount; ++k)
    if (pose[k]) near[k] = nearest(*pose[k], settings_.query_neighbors, -1);
  // The box only ever removes connections: ends in components that do not meet cannot join.
  std::vector<int> startSide = near[kStart], goalSide = near[kGoal];
  startSide.insert(startSide.end(), near[kStartOut].begin(), near[kStartOut].end());
  goalSide.insert(goalSide.end(), near[kGoalIn].begin(), near[kGoalIn].end());
  const auto meets = [&](int m, const std::vector<int>& others) {
    return std::any_of(others.begin(), others.end(),
                       [&](int o) { return roadmap_.sameComponent(m, o); });
  };
  bool any = false;
  for (int k = 0; k < kVirtualCount; ++k) {
    const std::vector<int>& others = k < kGoalIn ? goalSide : startSide;
    std::erase_if(near[k], [&](int m) { return !meets(m, others); });
    any = any || (k >= kGoalIn && !near[k].empty());
  }
  const bool jumps = pose[kStartOut] || pose[kGoalIn];
  if (!any && !jumps) return std::nullopt;

  // Lazy A*: links are checked against the box when popped, not when pushed, so only the
  // links the search actually walks are validated. Far edges are trusted as built.
  const int n = roadmap_.nodeCount();
  const auto size = static_cast<std::size_t>(n + kVirtualCount);
  const auto at = [&](int v) -> const Pose2& {
    return v < n ? roadmap_.node(v).q : *pose[static_cast<std::size_t>(v - n)];
  };
  // Per roadmap node: bit k set when it is among the candidates to join goal-side node k.
  std::vector<std::uint8_t> joins(static_cast<std::size_t>(n), 0);
  for (const int k : {kGoalIn, kGoal})
    for (const int m : near[k]) joins[static_cast<std::size_t>(m)] |= std::uint8_t(1u << k);
  std::vector<char> closed(size, 0);
  std::vector<double> best(size, kInfinity);  // best g of links known free
  std::vector<Parent> parent(size);

  std::priority_queue<Entry, std::vector<Entry>, Later> open;
  std::uint64_t seq = 0;
  const auto push = [&](Entry e) {
    const auto v = static_cast<std::size_t>(e.node);
    if (closed[v] || !(e.g < best[v])) return;
    if (e.checked) best[v] = e.g;
    e.f = e.g + planarDistance(at(e.node), b);
    e.seq = seq++;
    open.push(e);
  };
  // A path to be made and validated when popped; its estimate is the steering distance.
  const auto pushLocal = [&](double g, int from, int to) {
    push({0.0, g + steering_->distance(at(from), at(to)), to, from, Link::Local, -1, false, 0});
  };
  push({0.0, 0.0, n + kStart, -1, Link::None, -1, true, 0});

  bool found = false;
  while (!open.empty()) {
    Entry e = open.top();
    open.pop();
    const auto v = static_cast<std::size_t>(e.node);
    if (closed[v]) continue;
    if (!e.checked) {
      if (e.link == Link::Edge) {
        const DirectedPath& d = edgePaths_[static_cast<std::size_t>(e.index / 2)]
                                          [static_cast<std::size_t>(e.index % 2)];
        if (certainlyBlocked(d.path, &box) || !validator_->validate(walker_, d.path, &box))
          continue;
      } else {
        // Without the fallback the path's length is the steering distance the entry was
        // queued with: its cost stands.
        std::optional<PlanarPath> path = walk(at(e.parent), at(e.node), &box, false);
        if (!path) continue;
        e.index = static_cast<int>(local.size());
        local.push_back(std::move(*path));
      }
    }
    closed[v] = 1;
    parent[v] = {e.parent, e.link, e.index};
    if (e.node == n + kGoal) {
      found = true;
      break;
    }
    if (e.node >= n) {
      const int k = e.node - n;
      for (const int m : near[static_cast<std::size_t>(k)]) pushLocal(e.g, e.node, m);
      if (k == kStart && pose[kStartOut]) {
        const int i = step[kStartOut];
        push({0.0, e.g + local[static_cast<std::size_t>(i)].length(), n + kStartOut, e.node,
              Link::Local, i, true, 0});
      }
      if (k == kGoalIn) {
        const int i = step[kGoalIn];
        push({0.0, e.g + local[static_cast<std::size_t>(i)].length(), n + kGoal, e.node,
              Link::Local, i, true, 0});
      }
      // Straight across between the ends' extra poses (a to b itself was tried first).
      if (k == kStart || k == kStartOut) {
        if (pose[kGoalIn]) pushLocal(e.g, e.node, n + kGoalIn);
        if (k == kStartOut) pushLocal(e.g, e.node, n + kGoal);
      }
      continue;
    }
    for (const int id : roadmap_.incident(e.node)) {
      const RoadmapEdge& edge = roadmap_.edge(id);
      const int dir = edge.a == e.node ? 0 : 1;
      const int w = dir == 0 ? edge.b : edge.a;
      const DirectedPath& d =
          edgePaths_[static_cast<std::size_t>(id)][static_cast<std::size_t>(dir)];
      const double g = e.g + d.path.length();
      // Look at the box only for links that push() would queue.
      if (closed[static_cast<std::size_t>(w)] || !(g < best[static_cast<std::size_t>(w)])) continue;
      push({0.0, g, w, e.node, Link::Edge, 2 * id + dir, !mayTouch(d, box), 0});
    }
    for (const int k : {kGoalIn, kGoal})
      if (joins[v] & (1u << k)) pushLocal(e.g, e.node, n + k);
  }
  if (!found) return std::nullopt;

  // Back from the goal, then forward: every piece is a path validated above.
  std::vector<const PlanarPath*> pieces;
  for (int v = n + kGoal; v != n + kStart;) {
    const Parent& p = parent[static_cast<std::size_t>(v)];
    if (p.link == Link::Edge)
      pieces.push_back(
          &edgePaths_[static_cast<std::size_t>(p.index / 2)][static_cast<std::size_t>(p.index % 2)]
               .path);
    else
      pieces.push_back(&local[static_cast<std::size_t>(p.index)]);
    v = p.node;
  }
  PlanarPath result(a, steering_->settings().turning_radius);
  for (auto it = pieces.rbegin(); it != pieces.rend(); ++it) result.appendPath(**it);
  return result;
}

}  // namespace pivot
