#include "regrasp/RegraspPlanner.h"

#include <algorithm>
#include <cstdio>

#include "collision/SceneCheck.h"
#include "regrasp/PlanExtraction.h"
#include "regrasp/Reachability.h"

namespace pivot {

namespace {

constexpr double kMinDiffusionStep = 0.1;
constexpr double kMaxDiffusionStep = 2.0;
constexpr int kMaxWalkFailures = 200;
constexpr double kReachabilityShare = 0.1;
// Dropping regrasps: transfers with one grasp from a regrasp place to where a later one ends.
constexpr int kImproveRounds = 3;
constexpr int kConnectIterations = 150;
constexpr double kConnectMargin = 2.0;  ///< m around the two places
constexpr double kSamePlace = 0.05;     ///< nodes this close (planar, m) stand at one place

}  // namespace

RegraspPlanner::RegraspPlanner(const Scene& scene, const RegraspSettings& settings)
    : scene_(&scene),
      settings_(settings),
      rng_(settings.seed),
      world_(std::make_unique<CollisionWorld>(scene)),
      validator_(std::make_unique<MotionValidator>(*world_, settings.clearance)),
      steering_(scene.planner.turning_radius),
      walking_(
          WalkingSettings{scene.planner.walk_turning_radius, scene.planner.walk_linear_max, 0.3}) {
  walk_ = std::make_unique<WalkRoadmap>(scene, *world_, *validator_, walking_, settings_.walk);
  prm_ =
      std::make_unique<VisibilityPrm>(scene, *world_, *validator_, steering_, settings_, &trace_);
  roadmaps_ = std::make_unique<MultiplexedRoadmaps>(scene, *world_, *validator_, steering_,
                                                    walking_, *walk_, settings_, &trace_);
  diffusionStep_ = settings_.diffusion_step;
  plan_.scene = scene.name;
  plan_.seed = settings.seed;
  plan_.turning_radius = scene.planner.turning_radius;
}

RegraspPlanner::~RegraspPlanner() = default;

double RegraspPlanner::elapsed() const {
  if (!started_) return 0.0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - startTime_).count();
}

void RegraspPlanner::enter(Phase phase, const std::string& why) {
  const double now = elapsed();
  phaseTimes_.push_back({phaseName(phase_), now - phaseStart_});
  phaseStart_ = now;
  phase_ = phase;
  trace_.phase(phase, why);
}

std::string RegraspPlanner::visibilityEnd() const {
  const char* reason = prm_->stopReason();
  if (!reason) return "";
  if (std::string(reason) == "rule")
    return "visibility ended by the rule: " + std::to_string(settings_.visibility_stop) +
           " samples in a row added no guard";
  return "visibility ended at the cap of " + std::to_string(settings_.visibility_max_nodes) +
         " guards and connectors";
}

void RegraspPlanner::finish(PlanStatus status, const std::string& message) {
  if (finished_) return;
  finished_ = true;
  plan_.status = status;
  plan_.message = message;
  plan_.planning_time_s = elapsed();
  // The planning run (pipeline/PlanningRun) closes the trace, after the optimizer if solved.
  phaseTimes_.push_back({phaseName(phase_), elapsed() - phaseStart_});
}

void RegraspPlanner::seedObjectNode(int id) {
  if (seeded_[static_cast<std::size_t>(id)]) return;
  seeded_[static_cast<std::size_t>(id)] = 1;
  const RoadmapNode& node = prm_->roadmap().node(id);
  if (node.kind == NodeKind::Start || node.kind == NodeKind::Goal) return;  // multiplexed first
  std::vector<int> neighbours;
  const Roadmap& objects = prm_->roadmap();
  for (int e : objects.incident(id)) {
    const RoadmapEdge& edge = objects.edge(e);
    const int other = edge.a == id ? edge.b : edge.a;
    if (seeded_[static_cast<std::size_t>(other)]) neighbours.push_back(other);
  }
  roadmaps_->addObjectConfig(node.q, node.kind, id, neighbours);
}

void RegraspPlanner::trySolve() {
  if (!roadmaps_->connected()) return;
  path_ = roadmaps_->findPath();
  if (!path_) return;
  if (settings_.uses(Addition::DropRegrasps)) dropRegrasps();
  plan_.segments = extractSegments(*scene_, *roadmaps_, *path_);
  trace_.solution(path_->cost, path_->regrasps);
  finish(PlanStatus::Solved, "");
}

void RegraspPlanner::dropRegrasps() {
  // Each regrasp costs a walk and two grasp changes. Where the robot lets go only to hold the
  // box from another side further on, it can often keep its grasp and turn round with the box
  // instead, a move the roadmaps seldom hold: look for it directly, and let the search decide.
  for (int round = 0; round < kImproveRounds && path_->regrasps > 0; ++round) {
    struct Run {
      int grasp, first, last;
    };
    std::vector<Run> runs;
    for (const GraspNode& n : path_->nodes) {
      if (runs.empty() || runs.back().grasp != n.grasp)
        runs.push_back({n.grasp, n.node, n.node});
      else
        runs.back().last = n.node;
    }
    bool added = false;
    const auto stopped = [this] {
      return elapsed() > settings_.time_limit_s ||
             (cancel_ && cancel_->load(std::memory_order_relaxed));
    };
    // Connects grasp node (g, from) to g's nodes at `where`; returns the nodes reached.
    const auto connectTo = [&](int g, int from, const Pose2& where) {
      const Roadmap& held = roadmaps_->graspRoadmap(g);
      const TransferConnect connect(*scene_, *validator_, steering_, g);
      std::vector<int> reached;
      for (int target : roadmaps_->nodesNear(g, where, kSamePlace)) {
        if (target == from || stopped()) continue;
        const auto chain = connect.connect(held.node(from).q, held.node(target).q, rng_,
                                           kConnectIterations, kConnectMargin);
        if (chain && roadmaps_->addTransferChain(g, from, target, *chain))
          reached.push_back(target);
      }
      added = added || !reached.empty();
      return reached;
    };
    const auto placeOf = [&](const Run& run) {
      return roadmaps_->graspRoadmap(run.grasp).node(run.last).q;
    };
    for (std::size_t j = 0; j + 1 < runs.size(); ++j) {
      // Keep run j's grasp up to where a later run l ends; there the robot may hold the box
      // turned round, so it takes hold again from another side and goes on to where run l + 1
      // ends.
      const int g = runs[j].grasp;
      for (std::size_t l = j + 1; l < runs.size(); ++l) {
        for (int y : connectTo(g, runs[j].first, placeOf(runs[l]))) {
          if (l + 1 >= runs.size()) continue;
          for (const GraspNode& other : roadmaps_->linkEveryGraspAt({g, y}))
            connectTo(other.grasp, other.node, placeOf(runs[l + 1]));
        }
      }
    }
    if (!added) return;
    std::optional<MultiplexedPath> better = roadmaps_->findPath();
    if (!better || better->cost >= path_->cost - 1e-9) return;
    path_ = std::move(better);
  }
}

bool RegraspPlanner::seedPending() {
  // Object nodes that appeared since (diffusion, critical nodes on new edges), in id order.
  bool any = false;
  while (static_cast<int>(seeded_.size()) < prm_->roadmap().nodeCount()) {
    seeded_.push_back(0);
    domain_.push_back(std::numeric_limits<double>::infinity());
  }
  for (int id = 0; id < prm_->roadmap().nodeCount() && !finished_; ++id) {
    if (seeded_[static_cast<std::size_t>(id)]) continue;
    seedObjectNode(id);
    any = true;
    trySolve();
  }
  return any;
}

bool RegraspPlanner::diffuse() {
  // Narrow passages stay hard to hit by growing trees: keep adding passage crossings.
  if (settings_.uses(Addition::PassageCrossings) && rng_.uniform() < 0.25) {
    if (prm_->samplePassage(rng_)) seedPending();
    return true;
  }
  // Dynamic-domain RRT over box poses, from the nearest object node (paper Fig. 7, lines 20-29).
  const Pose2 target = !settings_.uses(Addition::NarrowSampling) || rng_.uniform() < 0.5
                           ? prm_->sampler().uniform(rng_)
                           : prm_->sampler().narrow(rng_).value_or(prm_->sampler().uniform(rng_));
  std::vector<int> near = prm_->nearest(target, 3.0, 1);
  if (near.empty()) near = prm_->nearest(target, 1e9, 1);
  if (near.empty()) return false;
  const int from = near.front();
  const Pose2 q0 = prm_->roadmap().node(from).q;
  const PlanarPath toward = steering_.path(q0, target);
  if (toward.length() > domain_[static_cast<std::size_t>(from)]) return false;
  const PlanarPath step = toward.prefix(diffusionStep_);
  double reached = step.length();
  const Assembly box = objectAssembly(*scene_);
  const bool whole = validator_->validate(box, step, nullptr, &reached);
  if (!whole) {
    domain_[static_cast<std::size_t>(from)] = settings_.diffusion_domain;
    diffusionStep_ = std::max(kMinDiffusionStep, diffusionStep_ * 0.8);
    if (reached < 0.05) return false;
  } else {
    diffusionStep_ = std::min(kMaxDiffusionStep, diffusionStep_ * 1.2);
  }
  const PlanarPath grown = whole ? step : step.prefix(reached);
  const int id = prm_->addNode(grown.end(), NodeKind::Diffusion);
  prm_->addEdge(from, id, grown);
  ++diffusionNodes_;
  seedPending();
  return true;
}

bool RegraspPlanner::step() {
  if (finished_) return false;
  if (!started_) {
    started_ = true;
    startTime_ = settings_.clock_start.value_or(std::chrono::steady_clock::now());
    trace_.phase(Phase::Walk);
    if (!settings_.uses(Addition::Reachability)) return true;
    // The proof is a shortcut for scenes that cannot be solved: it gets a tenth of the time.
    const ReachabilityResult reach = checkBoxReachability(*scene_, *world_, [this] {
      return elapsed() > kReachabilityShare * settings_.time_limit_s ||
             (cancel_ && cancel_->load(std::memory_order_relaxed));
    });
    if (reach.provenUnreachable) {
      finish(PlanStatus::Failed, reach.reason);
      return false;
    }
    return true;
  }
  switch (phase_) {
    case Phase::Walk:
      if (walk_->roadmap().nodeCount() < settings_.walk.nodes && walkFailures_ < kMaxWalkFailures) {
        walkFailures_ = walk_->grow(rng_, &trace_) ? 0 : walkFailures_ + 1;
        return true;
      }
      enter(Phase::Visibility);
      startNode_ = prm_->addNode(scene_->start, NodeKind::Start);
      goalNode_ = prm_->addNode(scene_->goal, NodeKind::Goal);
      if (settings_.method == PlannerMethod::DiffusionOnly)
        enter(Phase::Seeding, "visibility skipped (diffusion-only)");
      return true;
    case Phase::Visibility:
      if (!prm_->step(rng_)) enter(Phase::Seeding, visibilityEnd());
      return true;
    case Phase::Seeding: {
      if (seeded_.empty()) {
        roadmaps_->addStart(scene_->start, startNode_);
        roadmaps_->addGoal(scene_->goal, goalNode_);
        seeded_.assign(static_cast<std::size_t>(prm_->roadmap().nodeCount()), 0);
        domain_.assign(seeded_.size(), std::numeric_limits<double>::infinity());
        return true;
      }
      // Each object node in the order it was made, and a search after each (the paper's
      // Fig. 7, lines 14-19): the roadmaps grow only until they hold a path.
      if (seedNext_ < seeded_.size()) {
        seedObjectNode(static_cast<int>(seedNext_++));
        trySolve();
        return !finished_;
      }
      if (settings_.method == PlannerMethod::PrmOnly) {
        finish(PlanStatus::Failed,
               "no path through the roadmaps built from the object roadmap (prm-only runs no "
               "diffusion)");
        return false;
      }
      enter(Phase::Diffusion);
      return true;
    }
    case Phase::Diffusion:
      if (diffusionNodes_ >= settings_.diffusion_max_nodes) {
        finish(PlanStatus::Failed,
               "no path after " + std::to_string(diffusionNodes_) + " diffusion nodes");
        return false;
      }
      diffuse();
      return !finished_;
    default:
      return false;
  }
}

Plan RegraspPlanner::solve(const std::atomic<bool>* cancel, const ProgressCallback& progress) {
  cancel_ = cancel;
  auto lastReport = std::chrono::steady_clock::now();
  while (step()) {
    if (cancel && cancel->load(std::memory_order_relaxed)) {
      finish(PlanStatus::Failed, "cancelled");
      break;
    }
    if (elapsed() > settings_.time_limit_s) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "no path within the time limit of %g s",
                    settings_.time_limit_s);
      finish(PlanStatus::Timeout, buf);
      break;
    }
    if (progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - lastReport > std::chrono::milliseconds(100)) {
        lastReport = now;
        progress(this->progress());
      }
    }
  }
  if (progress) progress(this->progress());
  return plan();
}

PlannerProgress RegraspPlanner::progress() const {
  PlannerProgress p;
  p.phase = phase_;
  p.walk_nodes = walk_->roadmap().nodeCount();
  p.object_nodes = prm_->roadmap().nodeCount();
  p.critical_nodes = static_cast<int>(prm_->criticalNodes().size());
  p.grasp_nodes = roadmaps_->nodeCount();
  p.regrasp_links = roadmaps_->regraspRoadmap().edgeCount();
  p.elapsed_s = elapsed();
  return p;
}

Plan RegraspPlanner::plan() const {
  Plan p = plan_;
  Json stats = Json::object();
  stats["method"] = methodName(settings_.method);
  Json without = Json::array();
  for (const AdditionInfo& a : plannerAdditions())
    if (!settings_.uses(a.addition)) without.push_back(a.name);
  stats["without"] = without;
  Json phases = Json::object();
  for (const auto& [name, seconds] : phaseTimes_)
    if (name != "done") phases[name] = seconds;
  stats["phase_time_s"] = phases;
  stats["walk_nodes"] = walk_->roadmap().nodeCount();
  stats["walk_edges"] = walk_->roadmap().edgeCount();
  stats["object_nodes"] = prm_->roadmap().nodeCount();
  stats["object_edges"] = prm_->roadmap().edgeCount();
  stats["critical_nodes"] = prm_->criticalNodes().size();
  stats["visibility_nodes"] = prm_->visibilityNodes();
  // Why the visibility phase ended; the paper's rule, or our cap, or it never ran to its end.
  const char* reason = prm_->stopReason();
  stats["visibility_end"] = settings_.method == PlannerMethod::DiffusionOnly ? "skipped"
                            : reason                                         ? reason
                                                                             : "unfinished";
  stats["diffusion_nodes"] = diffusionNodes_;
  Json grasps = Json::array();
  for (int g = 0; g < roadmaps_->graspCount(); ++g)
    grasps.push_back({{"nodes", roadmaps_->graspRoadmap(g).nodeCount()},
                      {"edges", roadmaps_->graspRoadmap(g).edgeCount()}});
  stats["grasp_roadmaps"] = grasps;
  stats["regrasp_nodes"] = roadmaps_->regraspRoadmap().nodeCount();
  stats["regrasp_links"] = roadmaps_->regraspRoadmap().edgeCount();
  stats["collision_queries"] = world_->counters().collision;
  stats["distance_queries"] = world_->counters().distance;
  stats["trace_events"] = trace_.size();
  p.stats = stats;
  return p;
}

}  // namespace pivot
