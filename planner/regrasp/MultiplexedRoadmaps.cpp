#include "regrasp/MultiplexedRoadmaps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "plan/MotionTime.h"
#include "regrasp/WalkRound.h"

namespace pivot {

MultiplexedRoadmaps::MultiplexedRoadmaps(const Scene& scene, const CollisionWorld& world,
                                         const MotionValidator& validator,
                                         const ReedsSheppSteering& steering,
                                         const WalkingSteering& walking, const WalkRoadmap& walks,
                                         const RegraspSettings& settings, Trace* trace)
    : scene_(&scene),
      world_(&world),
      validator_(&validator),
      steering_(&steering),
      walking_(&walking),
      walks_(&walks),
      settings_(&settings),
      trace_(trace) {
  const int n = static_cast<int>(scene.grasps.size());
  for (int g = 0; g < n; ++g) {
    heldInEdgeFrame_.push_back(transferAssemblyInEdgeFrame(scene, g));
    robotHolding_.push_back(holdingRobotAssembly(scene, g));
  }
  grasp_.resize(static_cast<std::size_t>(n));
  grids_.assign(static_cast<std::size_t>(n), PlanarGrid(1.0));
  regraspNode_.resize(static_cast<std::size_t>(n));
  graspNodeOfObject_.resize(static_cast<std::size_t>(n));
  carryCost_.resize(static_cast<std::size_t>(n));
  global_.resize(static_cast<std::size_t>(n));
}

int MultiplexedRoadmaps::nodeCount() const {
  return static_cast<int>(globalNodes_.size());
}

int MultiplexedRoadmaps::globalId(const GraspNode& n) const {
  return global_[static_cast<std::size_t>(n.grasp)][static_cast<std::size_t>(n.node)];
}

PlanarPath MultiplexedRoadmaps::transferPath(int g, int a, int b) const {
  const Roadmap& r = grasp_[static_cast<std::size_t>(g)];
  // An edge made from b to a is the curve steered from b, walked backwards: the shortest path
  // from a to b may be another curve of the same length (ties in Reeds-Shepp), not the one
  // that was checked.
  for (const int e : r.incident(a)) {
    const RoadmapEdge& edge = r.edge(e);
    if (edge.a == b && edge.b == a)
      return steering_
          ->path(edgePoseForGrasp(*scene_, r.node(b).q, g),
                 edgePoseForGrasp(*scene_, r.node(a).q, g))
          .reversed();
  }
  return steering_->path(edgePoseForGrasp(*scene_, r.node(a).q, g),
                         edgePoseForGrasp(*scene_, r.node(b).q, g));
}

bool MultiplexedRoadmaps::tryEdge(int g, int node, int m) {
  Roadmap& r = grasp_[static_cast<std::size_t>(g)];
  const PlanarPath path = transferPath(g, node, m);
  if (!validator_->validate(heldInEdgeFrame_[static_cast<std::size_t>(g)], path)) return false;
  const int e = r.addEdge(node, m, path.length(), path.word());
  carryCost_[static_cast<std::size_t>(g)].push_back(
      settings_->uses(Addition::MotionTime) ? carrySeconds(settings_->motion_time, pathExtent(path))
                                            : path.length());
  components_.unite(globalId({g, node}), globalId({g, m}));
  if (trace_) trace_->edge({RoadmapRef::Kind::Grasp, g}, e, node, m, path.word(), path.length());
  return true;
}

void MultiplexedRoadmaps::connectInGrasp(int g, int node, const std::vector<int>& preferred) {
  Roadmap& r = grasp_[static_cast<std::size_t>(g)];
  const Pose2 q = r.node(node).q;
  // The object roadmap's neighbours first: its edges are free for the box, often for the robot
  // too, and they are the aligned moves through narrow places that nearest-first would miss.
  if (settings_->uses(Addition::ObjectEdges))
    for (int m : preferred) tryEdge(g, node, m);
  const Pose2 edge = edgePoseForGrasp(*scene_, q, g);
  std::vector<int> near;
  grids_[static_cast<std::size_t>(g)].near(q.x, q.y, settings_->grasp_radius, near);
  std::vector<std::pair<double, int>> scored;
  for (int m : near) {
    if (m == node || planarDistance(r.node(m).q, q) > settings_->grasp_radius) continue;
    if (settings_->uses(Addition::ObjectEdges) &&
        std::find(preferred.begin(), preferred.end(), m) != preferred.end())
      continue;
    scored.push_back({steering_->distance(edge, edgePoseForGrasp(*scene_, r.node(m).q, g)), m});
  }
  std::sort(scored.begin(), scored.end());
  int attempts = 0, sameComponent = 0;
  for (const auto& [d, m] : scored) {
    if (attempts >= settings_->grasp_neighbors) break;
    // Edges inside one component only shorten paths: a couple are worth their checks.
    const bool same = components_.find(globalId({g, node})) == components_.find(globalId({g, m}));
    if (same && sameComponent >= 2) continue;
    ++attempts;
    if (tryEdge(g, node, m) && same) ++sameComponent;
  }
}

int MultiplexedRoadmaps::addGraspNode(int g, const Pose2& q, NodeKind kind) {
  const int node = grasp_[static_cast<std::size_t>(g)].addNode(q, kind);
  grids_[static_cast<std::size_t>(g)].insert(node, q.x, q.y);
  global_[static_cast<std::size_t>(g)].push_back(components_.add());
  globalNodes_.push_back({g, node});
  // Every grasp node stands for a robot pose where a regrasp could start.
  const Pose2 robot = robotPoseForGrasp(*scene_, q, g);
  const int rn = regrasp_.addNode(robot, kind);
  regraspNode_[static_cast<std::size_t>(g)].push_back(rn);
  regraspOwner_.push_back({g, node});
  if (trace_) {
    trace_->node({RoadmapRef::Kind::Grasp, g}, node, q, kind);
    trace_->node({RoadmapRef::Kind::Regrasp, 0}, rn, robot, kind);
  }
  return node;
}

bool MultiplexedRoadmaps::addTransferChain(int g, int from, int to,
                                           const TransferConnect::Chain& chain) {
  std::vector<int> nodes{from};
  for (std::size_t i = 1; i + 1 < chain.boxes.size(); ++i)
    nodes.push_back(addGraspNode(g, chain.boxes[i], NodeKind::Diffusion));
  nodes.push_back(to);
  bool whole = true;
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    whole = (chain.forward[i] ? tryEdge(g, nodes[i], nodes[i + 1])
                              : tryEdge(g, nodes[i + 1], nodes[i])) &&
            whole;
  }
  return whole;
}

std::vector<int> MultiplexedRoadmaps::nodesNear(int g, const Pose2& q, double radius) const {
  std::vector<int> near, out;
  grids_[static_cast<std::size_t>(g)].near(q.x, q.y, radius, near);
  const Roadmap& r = grasp_[static_cast<std::size_t>(g)];
  for (int n : near)
    if (planarDistance(r.node(n).q, q) <= radius) out.push_back(n);
  std::sort(out.begin(), out.end());
  return out;
}

bool MultiplexedRoadmaps::linkRegrasp(const GraspNode& a, const GraspNode& b, const Pose2& q,
                                      const PrismPart& box, bool always) {
  const int ga = globalId(a), gb = globalId(b);
  const int ra = regraspNode_[static_cast<std::size_t>(a.grasp)][static_cast<std::size_t>(a.node)];
  const int rb = regraspNode_[static_cast<std::size_t>(b.grasp)][static_cast<std::size_t>(b.node)];
  std::optional<PlanarPath> walk;
  if (settings_->uses(Addition::WalkRound))
    walk = walkRoundBox(*scene_, *validator_, *walking_, q, a.grasp, b.grasp, box);
  if (!walk) {
    if (!always && components_.find(ga) == components_.find(gb)) return false;
    walk = walks_->query(regrasp_.node(ra).q, regrasp_.node(rb).q, box);
  }
  if (!walk) return false;
  const int e = regrasp_.addEdge(ra, rb, walk->length(), "walk");
  linkCost_.push_back(settings_->uses(Addition::MotionTime)
                          ? walkSeconds(settings_->motion_time, pathExtent(*walk)) +
                                settings_->motion_time.regraspSeconds()
                          : walk->length());
  walkOfLink_.push_back(std::move(*walk));
  components_.unite(ga, gb);
  if (trace_) trace_->regrasp(e, ra, rb, q, a.grasp, b.grasp, walkOfLink_.back());
  return true;
}

std::vector<GraspNode> MultiplexedRoadmaps::linkEveryGraspAt(const GraspNode& n) {
  const Pose2 q = grasp_[static_cast<std::size_t>(n.grasp)].node(n.node).q;
  const PrismPart box = objectPrismAt(*scene_, q);
  std::vector<GraspNode> linked;
  for (int g = 0; g < graspCount(); ++g) {
    if (g == n.grasp) continue;
    for (int m : nodesNear(g, q, 1e-9)) {
      const GraspNode other{g, m};
      if (angleDistance(grasp_[static_cast<std::size_t>(g)].node(m).q, q) > 1e-9) continue;
      if (walkBetween(n, other) || linkRegrasp(n, other, q, box, true)) linked.push_back(other);
    }
  }
  return linked;
}

std::vector<int> MultiplexedRoadmaps::addObjectConfig(const Pose2& q, NodeKind kind, int objectId,
                                                      const std::vector<int>& objectNeighbours) {
  std::vector<int> free;
  std::vector<GraspNode> added;
  for (int g = 0; g < graspCount(); ++g) {
    if (world_->collides(robotHolding_[static_cast<std::size_t>(g)], q)) continue;
    const int node = addGraspNode(g, q, kind);
    std::vector<int> preferred;
    auto& byObject = graspNodeOfObject_[static_cast<std::size_t>(g)];
    for (int o : objectNeighbours) {
      if (o >= 0 && o < static_cast<int>(byObject.size()) &&
          byObject[static_cast<std::size_t>(o)] >= 0)
        preferred.push_back(byObject[static_cast<std::size_t>(o)]);
    }
    if (objectId >= 0) {
      if (static_cast<int>(byObject.size()) <= objectId)
        byObject.resize(static_cast<std::size_t>(objectId) + 1, -1);
      byObject[static_cast<std::size_t>(objectId)] = node;
    }
    connectInGrasp(g, node, preferred);
    free.push_back(g);
    added.push_back({g, node});
  }
  // Regrasp links between the free grasps at q. A short walk round the box is always worth its
  // few checks; the walking roadmap's longer walks (the costliest queries) only join nodes not
  // yet connected some other way.
  const PrismPart box = objectPrismAt(*scene_, q);
  for (std::size_t i = 0; i < added.size(); ++i)
    for (std::size_t j = i + 1; j < added.size(); ++j)
      linkRegrasp(added[i], added[j], q, box, false);
  return free;
}

void MultiplexedRoadmaps::addStart(const Pose2& q, int objectId) {
  for (int g : addObjectConfig(q, NodeKind::Start, objectId))
    starts_.push_back(globalId({g, grasp_[static_cast<std::size_t>(g)].nodeCount() - 1}));
}

void MultiplexedRoadmaps::addGoal(const Pose2& q, int objectId) {
  for (int g : addObjectConfig(q, NodeKind::Goal, objectId))
    goals_.push_back(globalId({g, grasp_[static_cast<std::size_t>(g)].nodeCount() - 1}));
}

bool MultiplexedRoadmaps::isStart(const GraspNode& n) const {
  return std::find(starts_.begin(), starts_.end(), globalId(n)) != starts_.end();
}

bool MultiplexedRoadmaps::connected() {
  for (int s : starts_)
    for (int t : goals_)
      if (components_.find(s) == components_.find(t)) return true;
  return false;
}

const PlanarPath* MultiplexedRoadmaps::walkBetween(const GraspNode& a, const GraspNode& b) const {
  const int ra = regraspNode_[static_cast<std::size_t>(a.grasp)][static_cast<std::size_t>(a.node)];
  const int rb = regraspNode_[static_cast<std::size_t>(b.grasp)][static_cast<std::size_t>(b.node)];
  for (int e : regrasp_.incident(ra)) {
    const RoadmapEdge& edge = regrasp_.edge(e);
    if ((edge.a == ra && edge.b == rb) || (edge.a == rb && edge.b == ra))
      return &walkOfLink_[static_cast<std::size_t>(e)];
  }
  return nullptr;
}

std::optional<MultiplexedPath> MultiplexedRoadmaps::findPath() const {
  // Dijkstra over all roadmaps at once, from every start node to the nearest goal node, in
  // seconds of robot motion (or metres, without the motion-time addition).
  const std::size_t n = globalNodes_.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> previous(n, -1);
  std::vector<char> isGoal(n, 0);
  for (int t : goals_) isGoal[static_cast<std::size_t>(t)] = 1;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (int s : starts_) {
    dist[static_cast<std::size_t>(s)] = 0.0;
    open.push({0.0, s});
  }
  int reached = -1;
  while (!open.empty()) {
    // Plain variables, not a structured binding: the lambda below captures them (clang 14).
    const double d = open.top().first;
    const int u = open.top().second;
    open.pop();
    if (d > dist[static_cast<std::size_t>(u)]) continue;
    if (isGoal[static_cast<std::size_t>(u)]) {
      reached = u;
      break;
    }
    const GraspNode node = globalNodes_[static_cast<std::size_t>(u)];
    auto relax = [&](int v, double w) {
      const double nd = d + w;
      if (nd < dist[static_cast<std::size_t>(v)]) {
        dist[static_cast<std::size_t>(v)] = nd;
        previous[static_cast<std::size_t>(v)] = u;
        open.push({nd, v});
      }
    };
    const Roadmap& r = grasp_[static_cast<std::size_t>(node.grasp)];
    const std::vector<double>& carry = carryCost_[static_cast<std::size_t>(node.grasp)];
    for (int e : r.incident(node.node)) {
      const RoadmapEdge& edge = r.edge(e);
      relax(globalId({node.grasp, edge.a == node.node ? edge.b : edge.a}),
            carry[static_cast<std::size_t>(e)]);
    }
    const int rn =
        regraspNode_[static_cast<std::size_t>(node.grasp)][static_cast<std::size_t>(node.node)];
    for (int e : regrasp_.incident(rn)) {
      const RoadmapEdge& edge = regrasp_.edge(e);
      const int other = edge.a == rn ? edge.b : edge.a;
      relax(globalId(regraspOwner_[static_cast<std::size_t>(other)]),
            linkCost_[static_cast<std::size_t>(e)]);
    }
  }
  if (reached < 0) return std::nullopt;
  MultiplexedPath path;
  path.cost = dist[static_cast<std::size_t>(reached)];
  for (int v = reached; v >= 0; v = previous[static_cast<std::size_t>(v)])
    path.nodes.push_back(globalNodes_[static_cast<std::size_t>(v)]);
  std::reverse(path.nodes.begin(), path.nodes.end());
  for (std::size_t i = 1; i < path.nodes.size(); ++i)
    path.regrasps += path.nodes[i].grasp != path.nodes[i - 1].grasp ? 1 : 0;
  return path;
}

}  // namespace pivot
