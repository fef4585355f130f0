#include "optimize/PlanOptimizer.h"

#include <cmath>
#include <cstdio>

#include "collision/Assembly.h"
#include "plan/PlanValidator.h"
#include "regrasp/PlanExtraction.h"
#include "steering/ReedsShepp.h"
#include "steering/WalkingSteering.h"

namespace pivot {

namespace {

// Where a transfer keeping its grasp past a regrasp may leave the old one: m back from its end.
constexpr double kLeaveBack[] = {0.0, 0.5, 1.0, 2.0};
constexpr double kMinSaving = 1.0;  ///< s of motion a removed regrasp must save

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
    // Removed regrasps are checked with the plan validator together: when they fail it, the
    // plan goes on without them.
    const Plan before = plan;
    const OptimizeReport counts = report_;
    const std::size_t events = trace_ ? trace_->size() : 0;
    if (settings_.drop_regrasps) dropRegrasps(plan);
    if (report_.dropped_regrasps > 0 && !validatePlan(scene_, world_, plan).valid()) {
      plan = before;
      report_ = counts;
      if (trace_) trace_->truncate(events);
    }
    for (std::size_t i = 0; i < plan.segments.size(); ++i) {
      PlanSegment& seg = plan.segments[i];
      if (seg.type == PlanSegment::Type::Transfer) {
        shortcutTransfer(plan, static_cast<int>(i));
      } else {
        shortcutTransit(plan, static_cast<int>(i));
      }
    }
    report_.length_after = planLength(plan);
    return report_;
  }

 private:
  void note(const Plan& plan, const std::string& what) {
    if (trace_) trace_->optimize(what, planLength(plan));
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

  template <typename Try>
  void shortcut(Plan& plan, int index, double turnCost, const char* kind, Try attempt) {
    PlanSegment& seg = plan.segments[static_cast<std::size_t>(index)];
    const double before = segmentLength(seg, turnCost);
    int accepted = 0;
    // The whole segment first, then random pairs of samples.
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
    if (accepted == 0) return;
    report_.shortcuts += accepted;
    char buf[128];
    std::snprintf(buf, sizeof buf, "shortcut %s %d: %.3f m -> %.3f m (%d shortcuts)", kind, index,
                  before, segmentLength(seg, turnCost), accepted);
    note(plan, buf);
  }

  void shortcutTransfer(Plan& plan, int index) {
    shortcut(plan, index, 0.0, "transfer",
             [this](PlanSegment& s, std::size_t i, std::size_t j, const std::vector<double>& c) {
               return tryTransfer(s, i, j, c);
             });
  }

  void shortcutTransit(Plan& plan, int index) {
    shortcut(plan, index, 0.3, "transit",
             [this](PlanSegment& s, std::size_t i, std::size_t j, const std::vector<double>& c) {
               return tryTransit(s, i, j, c);
             });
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

  // A regrasp between two transfers where the grasp held before could carry the box on to
  // the second transfer's end: a Reeds-Shepp transfer from near the regrasp, and the walk
  // after it (if any) starting from that grasp.
  void dropRegrasps(Plan& plan) {
    std::vector<PlanSegment>& segs = plan.segments;
    for (std::size_t k = 1; k + 1 < segs.size(); ++k) {
      if (segs[k].type != PlanSegment::Type::Transit ||
          segs[k - 1].type != PlanSegment::Type::Transfer ||
          segs[k + 1].type != PlanSegment::Type::Transfer)
        continue;
      const PlanSegment& a = segs[k - 1];
      const PlanSegment& b = segs[k + 1];
      const std::vector<double> c = cumulative(a, 0.0);
      const PlanSample end = held(b.samples.back().object, a.grasp);
      const double before = planMotionSeconds(plan, settings_.motion_time);
      for (double back : kLeaveBack) {
        const std::size_t j = sampleBack(c, back);
        if (j == 0) continue;
        const PlanarPath path = rs_.path(*a.samples[j].edge, *end.edge);
        if (!validTransfer(a.grasp, path)) continue;
        Plan candidate = plan;
        std::vector<PlanSegment>& cs = candidate.segments;
        PlanSegment carried = cs[k - 1];
        carried.samples.resize(j);
        const PlanSegment more = joinedTransfer(a.grasp, path, a.samples[j], end);
        carried.samples.insert(carried.samples.end(), more.samples.begin(), more.samples.end());
        cs[k - 1] = std::move(carried);
        if (k + 2 < cs.size()) {
          const std::optional<PlanSegment> walk =
              rewalk(cs[k + 2], end.object, a.grasp, cs[k + 2].to_grasp);
          if (!walk) continue;
          cs[k + 2] = *walk;
        }
        cs.erase(cs.begin() + static_cast<std::ptrdiff_t>(k),
                 cs.begin() + static_cast<std::ptrdiff_t>(k) + 2);
        const double after = planMotionSeconds(candidate, settings_.motion_time);
        if (after > before - kMinSaving) continue;
        plan = std::move(candidate);
        ++report_.dropped_regrasps;
        char buf[128];
        std::snprintf(buf, sizeof buf, "removed regrasp %zu: %.0f s -> %.0f s of motion", k, before,
                      after);
        note(plan, buf);
        --k;  // the segment now at k may be another transit
        break;
      }
    }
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
  double total = 0.0;
  for (const PlanSegment& seg : plan.segments) total += segmentLength(seg, 0.0);
  return total;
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
  if (trace) trace->phase(Phase::Done);
  return report;
}

}  // namespace pivot
