#include "regrasp/WalkRoadmap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>
#ifdef WR_DEBUG
#include <cstdio>
#endif

namespace pivot {

namespace {

// Length of path parameter each sweep disc covers: shorter gives tighter discs, so fewer
// edges count as near the box, at the price of more discs per edge.
constexpr double kSweepChunk = 0.5;
// Extra room kept between a sweep disc and the box before an edge is trusted unchecked.
constexpr double kBoxMargin = 0.01;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Distance from a point to a rectangle (centre pose, half sizes); 0 inside.
double pointRectDistance(double x, double y, const Pose2& c, double hx, double hy) {
  const Pose2 local = relative(c, {x, y, 0.0});
  const double dx = std::max(std::abs(local.x) - hx, 0.0);
  const double dy = std::max(std::abs(local.y) - hy, 0.0);
  return std::hypot(dx, dy);
}

// How the search reached a node.
enum class Link : std::uint8_t { None, Edge, FromStart, ToGoal };

struct Entry {
  double f = 0.0;
  double g = 0.0;     // cost from the start through this link
  double base = 0.0;  // cost from the start to `parent`
  int node = -1;
  int parent = -1;
  Link link = Link::None;
  int index = -1;        // Edge: 2 * edge id + direction; FromStart / ToGoal: candidate index
  bool checked = false;  // the link is known to be free of the box, and `g` is exact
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
      sampler_(scene, world, walker_) {}

const PlanarPath& WalkRoadmap::edgePath(int edge, int from) const {
  const RoadmapEdge& e = roadmap_.edge(edge);
  return edgePaths_.at(static_cast<std::size_t>(edge))[e.a == from ? 0 : 1].path;
}

std::optional<PlanarPath> WalkRoadmap::walk(const Pose2& from, const Pose2& to,
                                            const PrismPart* box) const {
  PlanarPath path = steering_->path(from, to);
  if (validator_->validate(walker_, path, box)) return path;
  const double d = planarDistance(from, to);
  // Below linear_max the steering path already was the linear one.
  if (d >= steering_->settings().linear_max && d < settings_.linear_fallback_max) {
    path = steering_->linearPath(from, to);
    if (validator_->validate(walker_, path, box)) return path;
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
    d.sweep.push_back({(p0.x + p1.x) / 2.0, (p0.y + p1.y) / 2.0,
                       (s1 - s0) / 2.0 + walker_.radius});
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
  const std::optional<Pose2> q = sampler_.sample(rng);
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
    std::optional<PlanarPath> there = walk(*q, qm, nullptr);
    if (!there) continue;
    std::optional<PlanarPath> back = walk(qm, *q, nullptr);
    if (!back) continue;
    const std::string word = there->word();
    const double length = there->length();
    const int e = roadmap_.addEdge(id, m, length, word);
    edgePaths_.push_back({directed(std::move(*there)), directed(std::move(*back))});
    if (same) ++sameLinks;
    if (trace) trace->edge(ref, e, id, m, word, length);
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
  if (world_->distance(walker_, a, &box) < blocked || world_->distance(walker_, b, &box) < blocked)
    return std::nullopt;
  if (std::optional<PlanarPath> direct = walk(a, b, &box)) return direct;

  std::vector<int> from = nearest(a, settings_.query_neighbors, -1);
  std::vector<int> to = nearest(b, settings_.query_neighbors, -1);
  // The box only ever removes connections: ends in components that do not meet cannot join.
  const auto meets = [&](int n, const std::vector<int>& others) {
    return std::any_of(others.begin(), others.end(),
                       [&](int o) { return roadmap_.sameComponent(n, o); });
  };
  std::vector<int> fromKept, toKept;
  for (int n : from)
    if (meets(n, to)) fromKept.push_back(n);
  for (int n : to)
    if (meets(n, from)) toKept.push_back(n);
  if (fromKept.empty() || toKept.empty()) return std::nullopt;
  from = std::move(fromKept);
  to = std::move(toKept);

  // Lazy A*: links are checked against the box when popped, not when pushed, so only the
  // links the search actually walks are validated. Far edges are trusted as built.
  const int n = roadmap_.nodeCount();
  const int start = n, goal = n + 1;
  const auto size = static_cast<std::size_t>(n + 2);
  std::vector<char> closed(size, 0);
  std::vector<double> best(size, kInfinity);  // best g of links known free
  std::vector<Parent> parent(size);
  std::vector<int> goalLink(static_cast<std::size_t>(n), -1);
  for (std::size_t j = 0; j < to.size(); ++j)
    goalLink[static_cast<std::size_t>(to[j])] = static_cast<int>(j);
  std::vector<PlanarPath> fromPaths(from.size()), toPaths(to.size());

  const auto heuristic = [&](int v) {
    return v == goal ? 0.0 : planarDistance(roadmap_.node(v).q, b);
  };
  std::priority_queue<Entry, std::vector<Entry>, Later> open;
  std::uint64_t seq = 0;
  const auto push = [&](Entry e) {
    if (closed[static_cast<std::size_t>(e.node)] || !(e.g < best[static_cast<std::size_t>(e.node)]))
      return;
    if (e.checked) best[static_cast<std::size_t>(e.node)] = e.g;
    e.f = e.g + heuristic(e.node);
    e.seq = seq++;
    open.push(e);
  };
  push({0.0, 0.0, 0.0, start, -1, Link::None, -1, true, 0});

  bool found = false;
  while (!open.empty()) {
    Entry e = open.top();
    open.pop();
    const auto v = static_cast<std::size_t>(e.node);
    if (closed[v]) continue;
    if (!e.checked) {
      if (e.link == Link::Edge) {
        const DirectedPath& d =
            edgePaths_[static_cast<std::size_t>(e.index / 2)][static_cast<std::size_t>(e.index % 2)];
#ifdef WR_DEBUG
        { auto c0 = world_->counters().distance; bool ok = validator_->validate(walker_, d.path, &box);
          std::fprintf(stderr, "edge %d ok %d len %.2f dq %llu\n", e.index/2, ok, d.path.length(), (unsigned long long)(world_->counters().distance - c0));
          if (!ok) continue; }
#else
        if (!validator_->validate(walker_, d.path, &box)) continue;
#endif
      } else {
        const bool out = e.link == Link::FromStart;
        const Pose2& p = out ? a : roadmap_.node(e.parent).q;
        const Pose2& q = out ? roadmap_.node(e.node).q : b;
#ifdef WR_DEBUG
        auto c0 = world_->counters().distance;
#endif
        std::optional<PlanarPath> path = walk(p, q, &box);
#ifdef WR_DEBUG
        std::fprintf(stderr, "%s %d ok %d d %.2f dq %llu\n", out ? "from" : "to", e.index, (bool)path, planarDistance(p, q), (unsigned long long)(world_->counters().distance - c0));
#endif
        if (!path) continue;
        const double g = e.base + path->length();
        (out ? fromPaths : toPaths)[static_cast<std::size_t>(e.index)] = std::move(*path);
        // The fallback path may be longer than the estimate: queue it again at its true cost.
        if (g != e.g) {
          e.g = g;
          e.checked = true;
          push(e);
          continue;
        }
      }
    }
    closed[v] = 1;
    parent[v] = {e.parent, e.link, e.index};
    if (e.node == goal) {
      found = true;
      break;
    }
    if (e.node == start) {
      for (std::size_t i = 0; i < from.size(); ++i)
        push({0.0, steering_->distance(a, roadmap_.node(from[i]).q), 0.0, from[i], start,
              Link::FromStart, static_cast<int>(i), false, 0});
      continue;
    }
    const Pose2& qv = roadmap_.node(e.node).q;
    for (const int id : roadmap_.incident(e.node)) {
      const RoadmapEdge& edge = roadmap_.edge(id);
      const int dir = edge.a == e.node ? 0 : 1;
      const int w = dir == 0 ? edge.b : edge.a;
      const DirectedPath& d =
          edgePaths_[static_cast<std::size_t>(id)][static_cast<std::size_t>(dir)];
      push({0.0, e.g + d.path.length(), e.g, w, e.node, Link::Edge, 2 * id + dir,
            !mayTouch(d, box), 0});
    }
    if (const int j = goalLink[v]; j >= 0)
      push({0.0, e.g + steering_->distance(qv, b), e.g, goal, e.node, Link::ToGoal, j, false, 0});
  }
  if (!found) return std::nullopt;

  // Back from the goal, then forward: every piece is a path validated above.
  std::vector<const PlanarPath*> pieces;
  for (int v = goal; v != start;) {
    const Parent& p = parent[static_cast<std::size_t>(v)];
    switch (p.link) {
      case Link::Edge:
        pieces.push_back(&edgePaths_[static_cast<std::size_t>(p.index / 2)]
                                    [static_cast<std::size_t>(p.index % 2)]
                                        .path);
        break;
      case Link::FromStart:
        pieces.push_back(&fromPaths[static_cast<std::size_t>(p.index)]);
        break;
      case Link::ToGoal:
        pieces.push_back(&toPaths[static_cast<std::size_t>(p.index)]);
        break;
      case Link::None:
        break;
    }
    v = p.node;
  }
  PlanarPath result(a, steering_->settings().turning_radius);
  for (auto it = pieces.rbegin(); it != pieces.rend(); ++it) result.appendPath(**it);
  return result;
}

}  // namespace pivot
