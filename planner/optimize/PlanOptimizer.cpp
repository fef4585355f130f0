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
