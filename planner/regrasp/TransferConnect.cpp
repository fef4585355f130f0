#include "regrasp/TransferConnect.h"

#include <algorithm>
#include <limits>

namespace pivot {

namespace {

constexpr double kStep = 1.0;        ///< extension towards a random pose, m
constexpr double kMinAdvance = 0.1;  ///< shorter extensions add nothing, m
constexpr double kBackOff = 0.05;    ///< a blocked extension stops this far before the contact, m

}  // namespace

TransferConnect::TransferConnect(const Scene& scene, const MotionValidator& validator,
                                 const ReedsSheppSteering& steering, int grasp)
    : scene_(&scene),
      validator_(&validator),
      steering_(&steering),
      grasp_(grasp),
      held_(transferAssemblyInEdgeFrame(scene, grasp)) {}

int TransferConnect::extend(Tree& tree, const Pose2& target, double step, bool* reached) const {
  *reached = false;
  int nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < tree.edges.size(); ++i) {
    const double d = steering_->distance(tree.edges[i], target);
    if (d < best) {
      best = d;
      nearest = static_cast<int>(i);
    }
  }
  const Pose2 start = tree.edges[static_cast<std::size_t>(nearest)];
  const PlanarPath toward = steering_->path(start, target);
  const bool whole = step <= 0.0 || toward.length() <= step;
  const PlanarPath path = whole ? toward : toward.prefix(step);
  double contact = path.length();
  const bool free = validator_->validate(held_, path, nullptr, &contact);
  Pose2 end = target;
  if (!free || !whole) {
    // Stop short of the contact, and steer there afresh: the shortest path to a point of a
    // curve is not always that curve's piece, and only the path steered is what the roadmap
    // will follow.
    end = free ? path.end() : path.at(std::max(0.0, contact - kBackOff));
    const PlanarPath direct = steering_->path(start, end);
    if (direct.length() < kMinAdvance || !validator_->validate(held_, direct)) return -1;
  }
  *reached = free && whole;
  tree.edges.push_back(end);
  tree.parent.push_back(nearest);
  return static_cast<int>(tree.edges.size()) - 1;
}

void TransferConnect::shorten(std::vector<Pose2>& edges, std::vector<char>& forward) const {
  // Random trees zigzag: from each pose, go straight to the farthest later pose in reach.
  std::vector<Pose2> out{edges.front()};
  std::vector<char> dirs;
  for (std::size_t i = 0; i + 1 < edges.size();) {
    std::size_t next = i + 1;
    for (std::size_t j = edges.size() - 1; j > i + 1; --j) {
      if (validator_->validate(held_, steering_->path(edges[i], edges[j]))) {
        next = j;
        break;
      }
    }
    out.push_back(edges[next]);
    dirs.push_back(next == i + 1 ? forward[i] : 1);
    i = next;
  }
  edges = std::move(out);
  forward = std::move(dirs);
}

std::optional<TransferConnect::Chain> TransferConnect::connect(const Pose2& from, const Pose2& to,
                                                               Rng& rng, int iterations,
                                                               double margin) const {
  Tree a{{edgePoseForGrasp(*scene_, from, grasp_)}, {-1}};
  Tree b{{edgePoseForGrasp(*scene_, to, grasp_)}, {-1}};
  const Bounds& bounds = scene_->bounds;
  const double xmin = std::max(bounds.xmin, std::min(from.x, to.x) - margin);
  const double xmax = std::min(bounds.xmax, std::max(from.x, to.x) + margin);
  const double ymin = std::max(bounds.ymin, std::min(from.y, to.y) - margin);
  const double ymax = std::min(bounds.ymax, std::max(from.y, to.y) + margin);
  // The direct move first: often free, and then the cheapest.
  bool reached = false;
  extend(a, b.edges.front(), 0.0, &reached);
  if (reached) return Chain{{from, to}, {1}};
  bool growA = true;
  for (int i = 0; i < iterations; ++i) {
    Tree& grow = growA ? a : b;
    Tree& other = growA ? b : a;
    growA = !growA;
    const Pose2 target{rng.uniform(xmin, xmax), rng.uniform(ymin, ymax), rng.angle()};
    const int added = extend(grow, target, kStep, &reached);
    if (added < 0) continue;
    // Connect: the other tree heads for the new node, up to it or the first contact.
    const int met = extend(other, grow.edges[static_cast<std::size_t>(added)], 0.0, &reached);
    if (!reached) continue;
    // The two trees share a pose: tree a's node endA is tree b's node endB.
    const int endA = &grow == &a ? added : met;
    const int endB = &grow == &a ? met : added;
    Chain chain;
    std::vector<Pose2> edges;
    for (int n = endA; n >= 0; n = a.parent[static_cast<std::size_t>(n)])
      edges.push_back(a.edges[static_cast<std::size_t>(n)]);
    std::reverse(edges.begin(), edges.end());
    chain.forward.assign(edges.size() - 1, 1);
    for (int n = b.parent[static_cast<std::size_t>(endB)]; n >= 0;
         n = b.parent[static_cast<std::size_t>(n)]) {
      edges.push_back(b.edges[static_cast<std::size_t>(n)]);
      chain.forward.push_back(0);
    }
    shorten(edges, chain.forward);
    for (const Pose2& e : edges) chain.boxes.push_back(objectPoseFromEdge(*scene_, e, grasp_));
    chain.boxes.front() = from;
    chain.boxes.back() = to;
    return chain;
  }
  return std::nullopt;
}

}  // namespace pivot
