#include "regrasp/WalkRoadmap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>

#include "collision/RectDistance.h"
#include "regrasp/PassageGaps.h"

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

// One of a query's own nodes: an end, or a pose one straight step from it.
struct End {
  Pose2 q;
  bool goalSide = false;  // b or a pose next to b
  int step = -1;          // the fixed step between it and its end, in the query's paths
  std::vector<int> near;  // roadmap nodes it may join
};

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
  // The doors of the scene, from the obstacles' footprints: gaps the robot fits through facing
  // along them. Each goes in first, facing through, so no seed misses a door; facing both
  // ways, since the robot is not symmetric front to back (its knees) and the room to turn
  // found straight ahead of a door pose may not be found straight behind the flipped one.
  if (settings_.door_nodes) {
    const double width = std::max(r.sx, r.sy);
    for (const Pose2& g : passageGaps(world.footprintIndex(), width, 2.0 * width))
      for (const double turn : {0.0, std::numbers::pi / 2.0}) {
        bool free = false;
        for (const double flip : {0.0, std::numbers::pi}) {
          const Pose2 door{g.x, g.y, wrapAngle(g.yaw + turn + flip)};
          if (world.collides(walker_, door)) continue;
          doors_.push_back(door);
          free = true;
        }
        if (free) break;
      }
  }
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

std::optional<Pose2> WalkRoadmap::rayToRoom(const Pose2& q, double angle,
                                            const PrismPart* box) const {
  const double c = std::cos(q.yaw + angle), s = std::sin(q.yaw + angle);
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

std::vector<Pose2> WalkRoadmap::roomBeside(const Pose2& q, const PrismPart& box) const {
  // Backward first: a grasp pose faces the box. Only when that is blocked, sideways.
  if (std::optional<Pose2> back = rayToRoom(q, std::numbers::pi, &box)) return {*back};
  std::vector<Pose2> out;
  for (const double side : {std::numbers::pi / 2.0, -std::numbers::pi / 2.0})
    if (std::optional<Pose2> p = rayToRoom(q, side, &box)) out.push_back(*p);
  return out;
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
  const bool queued = doors_.empty() && !pending_.empty();
  if (!doors_.empty()) {
    q = doors_.front();
    doors_.pop_front();
  } else if (queued) {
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
    for (const double angle : {0.0, std::numbers::pi})
      if (std::optional<Pose2> p = rayToRoom(*q, angle, nullptr)) pending_.push_back(*p);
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

  // The search's own nodes, after the roadmap's: a, the poses one straight step from a where
  // the robot has room to turn, the same poses for b, then b. Grasp poses face the box
  // closely, and rotating there sweeps the footprint's corners into it.
  std::vector<PlanarPath> local;  // paths made for this query
  std::vector<End> ends{{a, false, -1, {}}};
  const auto addSteps = [&](const Pose2& q, double clearance, bool goalSide) {
    if (clearance >= room_) return;
    for (const Pose2& r : roomBeside(q, box)) {
      std::optional<PlanarPath> p = goalSide ? walk(r, q, &box, false) : walk(q, r, &box, false);
      if (!p) continue;
      ends.push_back({r, goalSide, static_cast<int>(local.size()), {}});
      local.push_back(std::move(*p));
    }
  };
  addSteps(a, clearA, false);
  addSteps(b, clearB, true);
  ends.push_back({b, true, -1, {}});
  const int endCount = static_cast<int>(ends.size());

  // The box only ever removes connections: ends in components that do not meet cannot join.
  std::vector<int> startSide, goalSide;
  for (End& end : ends) {
    end.near = nearest(end.q, settings_.query_neighbors, -1);
    std::vector<int>& side = end.goalSide ? goalSide : startSide;
    side.insert(side.end(), end.near.begin(), end.near.end());
  }
  const auto meets = [&](int m, const std::vector<int>& others) {
    return std::any_of(others.begin(), others.end(),
                       [&](int o) { return roadmap_.sameComponent(m, o); });
  };
  bool joinable = endCount > 2;  // the steps may join each other directly
  for (End& end : ends) {
    std::erase_if(end.near, [&](int m) { return !meets(m, end.goalSide ? startSide : goalSide); });
    joinable = joinable || !end.near.empty();
  }
  if (!joinable) return std::nullopt;

  // Lazy A*: links are checked against the box when popped, not when pushed, so only the
  // links the search actually walks are validated. Far edges are trusted as built.
  const int n = roadmap_.nodeCount();
  const int start = n, goal = n + endCount - 1;
  const auto size = static_cast<std::size_t>(n + endCount);
  const auto at = [&](int v) -> const Pose2& {
    return v < n ? roadmap_.node(v).q : ends[static_cast<std::size_t>(v - n)].q;
  };
  // Per roadmap node: bit k set when it is a candidate to join goal-side end k (k < 8: at most
  // a, two steps, two steps, b).
  std::vector<std::uint8_t> joins(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < endCount; ++k)
    if (ends[static_cast<std::size_t>(k)].goalSide)
      for (const int m : ends[static_cast<std::size_t>(k)].near)
        joins[static_cast<std::size_t>(m)] |= static_cast<std::uint8_t>(1u << k);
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
  push({0.0, 0.0, start, -1, Link::None, -1, true, 0});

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
    if (e.node == goal) {
      found = true;
      break;
    }
    if (e.node >= n) {
      const End& end = ends[static_cast<std::size_t>(e.node - n)];
      const auto pushStep = [&](int to, int i) {
        push({0.0, e.g + local[static_cast<std::size_t>(i)].length(), to, e.node, Link::Local, i,
              true, 0});
      };
      if (end.goalSide) {  // a pose next to b: its step into b
        pushStep(goal, end.step);
        continue;
      }
      for (const int m : end.near) pushLocal(e.g, e.node, m);
      for (int k = 1; k < endCount; ++k) {
        const End& other = ends[static_cast<std::size_t>(k)];
        if (other.goalSide && !(e.node == start && n + k == goal))
          pushLocal(e.g, e.node, n + k);  // straight across; a to b itself was tried first
        else if (!other.goalSide && e.node == start)
          pushStep(n + k, other.step);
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
    for (int k = 0; k < endCount; ++k)
      if (joins[v] & (1u << k)) pushLocal(e.g, e.node, n + k);
  }
  if (!found) return std::nullopt;

  // Back from the goal, then forward: every piece is a path validated above.
  std::vector<const PlanarPath*> pieces;
  for (int v = goal; v != start;) {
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
