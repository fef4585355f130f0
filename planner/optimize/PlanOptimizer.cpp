#include "optimize/PlanOptimizer.h"

#include <cmath>
#include <cstdio>

#include "collision/Assembly.h"
#include "plan/PlanValidator.h"
#include "regrasp/PlanExtraction.h"
#include "regrasp/TransferConnect.h"
#include "regrasp/WalkRound.h"
#include "steering/ReedsShepp.h"
#include "steering/WalkingSteering.h"

namespace pivot {

namespace {

// Where a transfer that removes a regrasp may leave the one before it (m back from its end) or
// join the one after it (m into it).
constexpr double kLeaveBack[] = {0.0, 0.5, 1.0, 2.0};
// A search for a transfer (one that removes a regrasp, or a transfer planned again):
// RRT-Connect extensions, and how far round the two places its random targets go (m).
constexpr int kConnectIterations = 150;
constexpr double kConnectMargin = 2.0;
constexpr double kFollowStep = 0.5;  ///< m between the poses a grasp follows another's way by
constexpr double kMinSaving = 1.0;   ///< s of motion a change of regrasps or transfers must save
// Where a regrasp may move: m along the box path, before or after it.
constexpr double kMoveAlong[] = {0.25, 0.5, 1.0, 1.5, 2.0};

bool regraspBetweenTransfers(const std::vector<PlanSegment>& segs, std::size_t k) {
  return k >= 1 && k + 1 < segs.size() && segs[k].type == PlanSegment::Type::Transit &&
         segs[k - 1].type == PlanSegment::Type::Transfer &&
         segs[k + 1].type == PlanSegment::Type::Transfer;
}

// Cumulative length along a segment's moving frame (edge frame or walking robot).
std::vector<double> cumulative(const PlanSegment& seg, double turnCost) {
  std::vector<double> c{0.0};
  for (std::size_t k = 1; k < seg.samples.size(); ++k) {
    const Pose2& a = seg.type == PlanSegment::Type::Transfer ? *seg.samples[k - 1].edge
                                                             : seg.samples[k - 1].robot;
    const Pose2& b =
        seg.type == PlanSegment::Type::Transfer ? *seg.samples[k].edge : seg.samples[k].robot;
    c.push_back(c.back() + planarDistance(a, b) + turnCost * angleDistance(a, b));
  }
  return c;
}

double segmentLength(const PlanSegment& seg, double turnCost) {
  return cumulative(seg, turnCost).back();
}

class Optimizer {
 public:
  Optimizer(const Scene& scene, const CollisionWorld& world, Rng& rng, Trace* trace,
            const OptimizeSettings& settings)
      : scene_(scene),
        world_(world),
        validator_(world, settings.clearance),
        rs_(scene.planner.turning_radius),
        walking_(
            WalkingSettings{scene.planner.walk_turning_radius, scene.planner.walk_linear_max, 0.3}),
        rng_(rng),
        trace_(trace),
        settings_(settings) {}

  OptimizeReport run(Plan& plan) {
    report_.length_before = planLength(plan);
    mergeRegrasps(plan);
    if (settings_.drop_regrasps) stage(plan, [this](Plan& p) { return dropRegrasps(p); });
    if (settings_.move_regrasps) stage(plan, [this](Plan& p) { return moveRegrasps(p); });
    for (std::size_t i = 0; i < plan.segments.size(); ++i) shortcut(plan, i);
    if (settings_.replan_transfers) stage(plan, [this](Plan& p) { return replanTransfers(p); });
    report_.length_after = planLength(plan);
    return report_;
  }

 private:
  void note(const Plan& plan, const std::string& what) {
    if (trace_) trace_->optimize(what, planLength(plan));
  }

  // One kind of change over the whole plan (`change` returns how many it made), checked with
  // the plan validator together: when they fail it, the plan, the counts and the trace go back
  // to before them.
  template <typename Change>
  void stage(Plan& plan, Change change) {
    const Plan before = plan;
    const OptimizeReport counts = report_;
    const std::size_t events = trace_ ? trace_->size() : 0;
    if (change(plan) > 0 && !validatePlan(scene_, world_, plan).valid()) {
      plan = before;
      report_ = counts;
      if (trace_) trace_->truncate(events);
    }
  }

  double motionSeconds(const Plan& plan) const {
    return planMotionSeconds(plan, settings_.motion_time);
  }

  // Tries to replace samples i..j of a transfer by a direct Reeds-Shepp path of the edge frame.
  bool tryTransfer(PlanSegment& seg, std::size_t i, std::size_t j, const std::vector<double>& c) {
    const PlanarPath path = rs_.path(*seg.samples[i].edge, *seg.samples[j].edge);
    if (path.length() >= (c[j] - c[i]) - 1e-6) return false;
    const Assembly held = transferAssemblyInEdgeFrame(scene_, seg.grasp);
    if (!validator_.validate(held, path)) return false;
    PlanSegment replacement = sampleTransfer(scene_, seg.grasp, path);
    // Keep the exact end samples, so segments still chain bit for bit.
    replacement.samples.front() = seg.samples[i];
    replacement.samples.back() = seg.samples[j];
    std::vector<PlanSample> out(seg.samples.begin(),
                                seg.samples.begin() + static_cast<std::ptrdiff_t>(i));
    out.insert(out.end(), replacement.samples.begin(), replacement.samples.end());
    out.insert(out.end(), seg.samples.begin() + static_cast<std::ptrdiff_t>(j) + 1,
               seg.samples.end());
    seg.samples = std::move(out);
    return true;
  }

  bool tryTransit(PlanSegment& seg, std::size_t i, std::size_t j, const std::vector<double>& c) {
    const PlanarPath path = walking_.path(seg.samples[i].robot, seg.samples[j].robot);
    const PlanSegment replacement =
        sampleTransit(seg.samples[i].object, seg.from_grasp, seg.to_grasp, path);
    if (segmentLength(replacement, 0.3) >= (c[j] - c[i]) - 1e-6) return false;
    const PrismPart box = objectPrismAt(scene_, seg.samples[i].object);
    if (!validator_.validate(walkingAssembly(scene_), path, &box)) return false;
    std::vector<PlanSample> out(seg.samples.begin(),
                                seg.samples.begin() + static_cast<std::ptrdiff_t>(i));
    out.insert(out.end(), replacement.samples.begin(), replacement.samples.end() - 1);
    out.insert(out.end(), seg.samples.begin() + static_cast<std::ptrdiff_t>(j), seg.samples.end());
    seg.samples = std::move(out);
    return true;
  }

  // Random shortcuts of one segment by `attempt`, the whole segment first; how many held.
  template <typename Try>
  int shortcutSamples(PlanSegment& seg, double turnCost, Try attempt) {
    int accepted = 0;
    for (int a = -1; a < settings_.shortcut_attempts && seg.samples.size() > 2; ++a) {
      const std::vector<double> c = cumulative(seg, turnCost);
      const std::size_t n = seg.samples.size();
      std::size_t i = 0, j = n - 1;
      if (a >= 0) {
        i = static_cast<std::size_t>(rng_.below(n));
        j = static_cast<std::size_t>(rng_.below(n));
        if (i > j) std::swap(i, j);
        if (j - i < 2) continue;
      }
      if (attempt(seg, i, j, c)) ++accepted;
    }
    return accepted;
  }

  int shortcutTransfer(PlanSegment& seg) {
    return shortcutSamples(
        seg, 0.0,
        [this](PlanSegment& s, std::size_t i, std::size_t j, const std::vector<double>& c) {
          return tryTransfer(s, i, j, c);
        });
  }

  int shortcutTransit(PlanSegment& seg) {
    return shortcutSamples(seg, 0.3,
                           [this](PlanSegment& s, std::size_t i, std::size_t j,
                                  const std::vector<double>& c) { return tryTransit(s, i, j, c); });
  }

  void shortcut(Plan& plan, std::size_t index) {
    PlanSegment& seg = plan.segments[index];
    const bool transfer = seg.type == PlanSegment::Type::Transfer;
    const double turnCost = transfer ? 0.0 : 0.3;
    const double before = segmentLength(seg, turnCost);
    const int accepted = transfer ? shortcutTransfer(seg) : shortcutTransit(seg);
    if (accepted == 0) return;
    report_.shortcuts += accepted;
    char buf[128];
    std::snprintf(buf, sizeof buf, "shortcut %s %zu: %.3f m -> %.3f m (%d shortcuts)",
                  transfer ? "transfer" : "transit", index, before, segmentLength(seg, turnCost),
                  accepted);
    note(plan, buf);
  }

  bool validTransfer(int grasp, const PlanarPath& edgePath) const {
    return validator_.validate(transferAssemblyInEdgeFrame(scene_, grasp), edgePath);
  }

  // The transfer with `grasp` along `edgePath`, its end samples exactly `first` and `last`.
  PlanSegment joinedTransfer(int grasp, const PlanarPath& edgePath, const PlanSample& first,
                             const PlanSample& last) const {
    PlanSegment seg = sampleTransfer(scene_, grasp, edgePath);
    seg.samples.front() = first;
    seg.samples.back() = last;
    return seg;
  }

  PlanSample held(const Pose2& object, int grasp) const {
    return {object, robotPoseForGrasp(scene_, object, grasp),
            edgePoseForGrasp(scene_, object, grasp)};
  }

  // A walk round the box standing at `box` from grasp `from` to grasp `to`: straight by the
  // walking steering, or the middle of `walk` (a walk from another grasp there) joined to the
  // new ends.
  std::optional<PlanSegment> rewalk(const PlanSegment& walk, const Pose2& box, int from,
                                    int to) const {
    const Pose2 start = robotPoseForGrasp(scene_, box, from);
    const Pose2 goal = robotPoseForGrasp(scene_, box, to);
    const PrismPart standing = objectPrismAt(scene_, box);
    const Assembly walker = walkingAssembly(scene_);
    const PlanarPath direct = walking_.path(start, goal);
    if (validator_.validate(walker, direct, &standing)) return sampleTransit(box, from, to, direct);
    const std::size_t n = walk.samples.size();
    if (n < 3) return std::nullopt;
    const std::size_t step = std::max<std::size_t>(1, n / 40);
    std::optional<PlanarPath> in, out;
    std::size_t u = 0, v = n - 1;
    for (std::size_t i = 0; i < n / 2 && !in; i += step) {
      PlanarPath p = walking_.path(start, walk.samples[i].robot);
      if (validator_.validate(walker, p, &standing)) in = std::move(p), u = i;
    }
    for (std::size_t i = n - 1; i > u + 1 && i >= n / 2 && !out; i = i > step ? i - step : 0) {
      PlanarPath p = walking_.path(walk.samples[i].robot, goal);
      if (validator_.validate(walker, p, &standing)) out = std::move(p), v = i;
    }
    if (!in || !out) return std::nullopt;
    // The kept middle was checked against the box where it stood; near the box's new place
    // it must clear that too, by a sample step more than the validator asks.
    const double near = walker.radius + std::hypot(scene_.object_sx, scene_.object_sy) / 2.0;
    for (std::size_t i = u; i <= v; ++i) {
      const Pose2& q = walk.samples[i].robot;
      if (planarDistance(q, box) < near &&
          world_.distance(walker, q, &standing) < settings_.clearance + kSampleStepM)
        return std::nullopt;
    }
    PlanSegment seg = sampleTransit(box, from, to, *in);
    for (std::size_t i = u + 1; i < v; ++i) seg.samples.push_back({box, walk.samples[i].robot, {}});
    const PlanSegment tail = sampleTransit(box, from, to, *out);
    seg.samples.insert(seg.samples.end(), tail.samples.begin(), tail.samples.end());
    seg.samples.front().robot = start;
    seg.samples.back().robot = goal;
    return seg;
  }

  // Index of the last sample at least `d` m back from a segment's end.
  static std::size_t sampleBack(const std::vector<double>& c, double d) {
    std::size_t i = 0;
    while (i + 1 < c.size() && c[i + 1] <= c.back() - d) ++i;
    return i;
  }

  // How a transfer that removes a regrasp is found, cheapest first.
  enum class Carry { Direct, Follow, Search };

  // Grasp g carrying the box through the box poses of `samples` (another grasp's transfer):
  // Reeds-Shepp moves of g's supporting edge between poses about kFollowStep m apart.
  std::optional<PlanarPath> followPath(int g, const std::vector<PlanSample>& samples) const {
    std::vector<Pose2> edges{edgePoseForGrasp(scene_, samples.front().object, g)};
    double run = 0.0;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      run += planarDistance(samples[i - 1].object, samples[i].object);
      if (run < kFollowStep && i + 1 < samples.size()) continue;
      edges.push_back(edgePoseForGrasp(scene_, samples[i].object, g));
      run = 0.0;
    }
    PlanarPath path(edges.front(), scene_.planner.turning_radius);
    for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
      const PlanarPath piece = rs_.path(edges[i], edges[i + 1]);
      if (!validTransfer(g, piece)) return std::nullopt;
      path.appendPath(piece);
    }
    return path;
  }

  // A transfer of grasp g from one sample to another: the Reeds-Shepp path of its supporting
  // edge; or through the box poses of `along`, the other grasp's transfer between the two; or
  // a TransferConnect chain between the two box poses.
  std::optional<PlanarPath> carryPath(int g, const PlanSample& from, const PlanSample& to,
                                      Carry how, const std::vector<PlanSample>& along) {
    if (how == Carry::Follow) return followPath(g, along);
    if (how == Carry::Search) {
      const TransferConnect connect(scene_, validator_, rs_, g);
      const auto chain =
          connect.connect(from.object, to.object, rng_, kConnectIterations, kConnectMargin);
      if (!chain) return std::nullopt;
      return chainPath(g, *chain);
    }
    PlanarPath path = rs_.path(*from.edge, *to.edge);
    if (!validTransfer(g, path)) return std::nullopt;
    return path;
  }

  // Regrasp k removed by the grasp held before it carrying on, from `back` m before the
  // regrasp to where the transfer after it ends; the walk after that (if any) then starts
  // from that grasp.
  std::optional<Plan> keepEarlierGrasp(const Plan& plan, std::size_t k, double back, Carry how) {
    const PlanSegment& a = plan.segments[k - 1];
    const PlanSegment& b = plan.segments[k + 1];
    const std::size_t j = sampleBack(cumulative(a, 0.0), back);
    if (j == 0) return std::nullopt;
    const PlanSample end = held(b.samples.back().object, a.grasp);
    const std::optional<PlanarPath> path = carryPath(a.grasp, a.samples[j], end, how, b.samples);
    if (!path) return std::nullopt;
    Plan candidate = plan;
    std::vector<PlanSegment>& cs = candidate.segments;
    std::vector<PlanSample>& carried = cs[k - 1].samples;
    carried.resize(j);
    const PlanSegment more = joinedTransfer(a.grasp, *path, a.samples[j], end);
    carried.insert(carried.end(), more.samples.begin(), more.samples.end());
    if (k + 2 < cs.size()) {
      std::optional<PlanSegment> walk = rewalk(cs[k + 2], end.object, a.grasp, cs[k + 2].to_grasp);
      if (!walk) return std::nullopt;
      cs[k + 2] = std::move(*walk);
    }
    cs.erase(cs.begin() + static_cast<std::ptrdiff_t>(k),
             cs.begin() + static_cast<std::ptrdiff_t>(k) + 2);
    return candidate;
  }

  // Regrasp k removed by the grasp taken there carrying the box from where the transfer
  // before it starts to `on` m into the transfer after it; the walk before that (if any) then
  // ends at that grasp.
  std::optional<Plan> keepLaterGrasp(const Plan& plan, std::size_t k, double on, Carry how) {
    const PlanSegment& a = plan.segments[k - 1];
    const PlanSegment& b = plan.segments[k + 1];
    if (k >= 2 && plan.segments[k - 2].type != PlanSegment::Type::Transit) return std::nullopt;
    const std::vector<double> c = cumulative(b, 0.0);
    std::size_t i = 0;
    while (i + 1 < c.size() && c[i] < on) ++i;
    if (i + 1 >= b.samples.size()) return std::nullopt;
    const PlanSample first = held(a.samples.front().object, b.grasp);
    const std::optional<PlanarPath> path = carryPath(b.grasp, first, b.samples[i], how, a.samples);
    if (!path) return std::nullopt;
    Plan candidate = plan;
    std::vector<PlanSegment>& cs = candidate.segments;
    PlanSegment carried = joinedTransfer(b.grasp, *path, first, b.samples[i]);
    carried.samples.insert(carried.samples.end(),
                           b.samples.begin() + static_cast<std::ptrdiff_t>(i) + 1, b.samples.end());
    cs[k + 1] = std::move(carried);
    if (k >= 2) {
      std::optional<PlanSegment> walk =
          rewalk(cs[k - 2], first.object, cs[k - 2].from_grasp, b.grasp);
      if (!walk) return std::nullopt;
      cs[k - 2] = std::move(*walk);
    }
    cs.erase(cs.begin() + static_cast<std::ptrdiff_t>(k) - 1,
             cs.begin() + static_cast<std::ptrdiff_t>(k) + 1);
    return candidate;
  }

  // Each regrasp between two transfers removed where one of its two grasps can carry the box
  // through it and that saves robot motion: Reeds-Shepp transfers from near the regrasp first,
  // then from the regrasp place itself along the other grasp's way, then a search; the least
  // motion of the first way that gives any wins.
  int dropRegrasps(Plan& plan) {
    int dropped = 0;
    for (std::size_t k = 1; k + 1 < plan.segments.size(); ++k) {
      if (!regraspBetweenTransfers(plan.segments, k)) continue;
      const double before = motionSeconds(plan);
      double bestSeconds = before - kMinSaving;
      std::optional<Plan> best;
      for (Carry how : {Carry::Direct, Carry::Follow, Carry::Search}) {
        for (double d : kLeaveBack) {
          if (how != Carry::Direct && d > 0.0) break;
          for (bool earlier : {true, false}) {
            std::optional<Plan> candidate =
                earlier ? keepEarlierGrasp(plan, k, d, how) : keepLaterGrasp(plan, k, d, how);
            if (!candidate) continue;
            const double seconds = motionSeconds(*candidate);
            if (seconds >= bestSeconds) continue;
            bestSeconds = seconds;
            best = std::move(candidate);
          }
        }
        if (best) break;
      }
      if (!best) continue;
      plan = std::move(*best);
      ++dropped;
      ++report_.dropped_regrasps;
      char buf[128];
      std::snprintf(buf, sizeof buf, "removed regrasp %zu: %.0f s -> %.0f s of motion", k, before,
                    bestSeconds);
      note(plan, buf);
      k = 0;  // the plan is shorter: look again from its start
    }
    return dropped;
  }

  // The Reeds-Shepp path of grasp g's supporting edge along a TransferConnect chain.
  PlanarPath chainPath(int g, const TransferConnect::Chain& chain) const {
    std::vector<Pose2> edges;
    for (const Pose2& box : chain.boxes) edges.push_back(edgePoseForGrasp(scene_, box, g));
    PlanarPath path(edges.front(), scene_.planner.turning_radius);
    for (std::size_t i = 0; i + 1 < edges.size(); ++i)
      path.appendPath(chain.forward[i] ? rs_.path(edges[i], edges[i + 1])
                                       : rs_.path(edges[i + 1], edges[i]).reversed());
    return path;
  }

  // Each transfer planned again from its first box pose to its last, with its grasp, and
  // shortcut: the roadmaps' way may wind where a new tree finds a shorter one. Kept when it
  // saves motion over the transfer as shortcut already.
  int replanTransfers(Plan& plan) {
    int replanned = 0;
    for (std::size_t k = 0; k < plan.segments.size(); ++k) {
      const PlanSegment& seg = plan.segments[k];
      if (seg.type != PlanSegment::Type::Transfer || seg.samples.size() < 3) continue;
      // No path between the ends is shorter than the free Reeds-Shepp one, nor turns less than
      // from the first heading to the last: skip the transfers that could not save a second.
      const Pose2& first = *seg.samples.front().edge;
      const Pose2& last = *seg.samples.back().edge;
      const MotionTimeModel& model = settings_.motion_time;
      const double length = segmentLength(seg, 0.0);
      const double turning = segmentLength(seg, 1.0) - length;
      const double spare = model.carry_s_per_m * (length - rs_.path(first, last).length()) +
                           model.carry_s_per_rad * (turning - angleDistance(first, last));
      if (spare < kMinSaving) continue;
      const TransferConnect connect(scene_, validator_, rs_, seg.grasp);
      const auto chain = connect.connect(seg.samples.front().object, seg.samples.back().object,
                                         rng_, kConnectIterations, kConnectMargin);
      if (!chain) continue;
      const PlanarPath path = chainPath(seg.grasp, *chain);
      if (path.length() >= length) continue;
      Plan candidate = plan;
      PlanSegment& again = candidate.segments[k];
      again = joinedTransfer(seg.grasp, path, seg.samples.front(), seg.samples.back());
      shortcutTransfer(again);
      const double before = motionSeconds(plan), after = motionSeconds(candidate);
      if (after > before - kMinSaving) continue;
      plan = std::move(candidate);
      ++replanned;
      ++report_.replanned_transfers;
      char buf[128];
      std::snprintf(buf, sizeof buf, "planned transfer %zu again: %.3f m -> %.3f m", k, length,
                    segmentLength(plan.segments[k], 0.0));
      note(plan, buf);
    }
    return replanned;
  }

  // The walk of a regrasp moved to where the box stands at `box`: round the box, or the old
  // walk's middle joined to the new ends.
  std::optional<PlanSegment> walkAt(const PlanSegment& old, const Pose2& box, int from,
                                    int to) const {
    const PrismPart standing = objectPrismAt(scene_, box);
    const auto round = walkRoundBox(scene_, validator_, walking_, box, from, to, standing);
    if (!round) return rewalk(old, box, from, to);
    PlanSegment seg = sampleTransit(box, from, to, *round);
    seg.samples.front().robot = robotPoseForGrasp(scene_, box, from);
    seg.samples.back().robot = robotPoseForGrasp(scene_, box, to);
    return seg;
  }

  // Regrasp k moved `d` m back along the transfer before it: the grasp taken there carries the
  // box to where the old one was taken.
  std::optional<Plan> regraspEarlier(const Plan& plan, std::size_t k, double d) const {
    const PlanSegment& a = plan.segments[k - 1];
    const PlanSegment& b = plan.segments[k + 1];
    const std::vector<double> c = cumulative(a, 0.0);
    if (c.back() < d) return std::nullopt;
    const std::size_t i = sampleBack(c, d);
    if (i == 0) return std::nullopt;
    const Pose2 box = a.samples[i].object;
    const PlanSample take = held(box, b.grasp);
    const PlanarPath carry = rs_.path(*take.edge, *b.samples.front().edge);
    if (!validTransfer(b.grasp, carry)) return std::nullopt;
    std::optional<PlanSegment> walk = walkAt(plan.segments[k], box, a.grasp, b.grasp);
    if (!walk) return std::nullopt;
    Plan out = plan;
    out.segments[k - 1].samples.resize(i + 1);
    PlanSegment second = joinedTransfer(b.grasp, carry, take, b.samples.front());
    second.samples.insert(second.samples.end(), b.samples.begin() + 1, b.samples.end());
    out.segments[k] = std::move(*walk);
    out.segments[k + 1] = std::move(second);
    return out;
  }

  // Regrasp k moved `d` m on along the transfer after it: the grasp let go carries the box on
  // to there.
  std::optional<Plan> regraspLater(const Plan& plan, std::size_t k, double d) const {
    const PlanSegment& a = plan.segments[k - 1];
    const PlanSegment& b = plan.segments[k + 1];
    const std::vector<double> c = cumulative(b, 0.0);
    std::size_t j = 0;
    while (j < c.size() && c[j] < d) ++j;
    if (j + 1 >= b.samples.size()) return std::nullopt;
    const Pose2 box = b.samples[j].object;
    const PlanSample let = held(box, a.grasp);
    const PlanarPath carry = rs_.path(*a.samples.back().edge, *let.edge);
    if (!validTransfer(a.grasp, carry)) return std::nullopt;
    std::optional<PlanSegment> walk = walkAt(plan.segments[k], box, a.grasp, b.grasp);
    if (!walk) return std::nullopt;
    Plan out = plan;
    const PlanSegment more = joinedTransfer(a.grasp, carry, a.samples.back(), let);
    std::vector<PlanSample>& first = out.segments[k - 1].samples;
    first.insert(first.end(), more.samples.begin() + 1, more.samples.end());
    out.segments[k] = std::move(*walk);
    std::vector<PlanSample>& second = out.segments[k + 1].samples;
    second.erase(second.begin(), second.begin() + static_cast<std::ptrdiff_t>(j));
    return out;
  }

  // Each regrasp between two transfers moved up to 2 m along the box path, to where the whole
  // plan takes least motion: the search placed it at a roadmap node, the walk round the box
  // may be shorter a little before or after.
  int moveRegrasps(Plan& plan) {
    int moved = 0;
    for (std::size_t k = 1; k + 1 < plan.segments.size(); ++k) {
      if (!regraspBetweenTransfers(plan.segments, k)) continue;
      const double before = motionSeconds(plan);
      double bestSeconds = before - kMinSaving, shift = 0.0;
      std::optional<Plan> best;
      for (double d : kMoveAlong) {
        for (double sign : {-1.0, 1.0}) {
          std::optional<Plan> candidate =
              sign < 0 ? regraspEarlier(plan, k, d) : regraspLater(plan, k, d);
          if (!candidate) continue;
          const double seconds = motionSeconds(*candidate);
          if (seconds >= bestSeconds) continue;
          bestSeconds = seconds;
          shift = sign * d;
          best = std::move(candidate);
        }
      }
      if (!best) continue;
      plan = std::move(*best);
      ++moved;
      ++report_.moved_regrasps;
      char buf[128];
      std::snprintf(buf, sizeof buf, "moved regrasp %zu %.2f m %s: %.0f s -> %.0f s of motion", k,
                    std::abs(shift), shift < 0 ? "back" : "on", before, bestSeconds);
      note(plan, buf);
    }
    return moved;
  }

  // A transit back to the grasp it left changes nothing; consecutive transits are one walk.
  void mergeRegrasps(Plan& plan) {
    std::vector<PlanSegment>& segs = plan.segments;
    bool changed = true;
    while (changed) {
      changed = false;
      for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
        if (segs[i].type == PlanSegment::Type::Transit &&
            segs[i + 1].type == PlanSegment::Type::Transit) {
          segs[i].samples.insert(segs[i].samples.end(), segs[i + 1].samples.begin() + 1,
                                 segs[i + 1].samples.end());
          segs[i].to_grasp = segs[i + 1].to_grasp;
          segs.erase(segs.begin() + static_cast<std::ptrdiff_t>(i) + 1);
          changed = true;
          break;
        }
      }
      for (std::size_t i = 0; i < segs.size() && !changed; ++i) {
        if (segs[i].type != PlanSegment::Type::Transit || segs[i].from_grasp != segs[i].to_grasp)
          continue;
        const bool before = i > 0 && segs[i - 1].type == PlanSegment::Type::Transfer;
        const bool after = i + 1 < segs.size() && segs[i + 1].type == PlanSegment::Type::Transfer;
        if (before && after) {
          segs[i - 1].samples.insert(segs[i - 1].samples.end(), segs[i + 1].samples.begin() + 1,
                                     segs[i + 1].samples.end());
          segs.erase(segs.begin() + static_cast<std::ptrdiff_t>(i),
                     segs.begin() + static_cast<std::ptrdiff_t>(i) + 2);
        } else {
          segs.erase(segs.begin() + static_cast<std::ptrdiff_t>(i));
        }
        ++report_.merged_regrasps;
        note(plan, "merged a regrasp that changed nothing");
        changed = true;
      }
    }
  }

  const Scene& scene_;
  const CollisionWorld& world_;
  MotionValidator validator_;
  ReedsSheppSteering rs_;
  WalkingSteering walking_;
  Rng& rng_;
  Trace* trace_;
  OptimizeSettings settings_;
  OptimizeReport report_;
};

}  // namespace

double planLength(const Plan& plan) {
  return planLengths(plan).total();
}

OptimizeReport optimizePlan(const Scene& scene, const CollisionWorld& world, Plan& plan, Rng& rng,
                            Trace* trace, const OptimizeSettings& settings) {
  if (trace) trace->phase(Phase::Optimization);
  Plan candidate = plan;
  OptimizeReport report = Optimizer(scene, world, rng, trace, settings).run(candidate);
  if (validatePlan(scene, world, candidate).valid() &&
      report.length_after <= report.length_before + 1e-9) {
    plan.segments = std::move(candidate.segments);
  } else {
    report.kept_original = true;
    report.length_after = report.length_before;
  }
  return report;
}

}  // namespace pivot
