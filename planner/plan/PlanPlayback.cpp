#include "plan/PlanPlayback.h"

#include <algorithm>
#include <cmath>

namespace pivot {
PlanPlayback::PlanPlayback(const Plan& plan, PlaybackSpeeds speeds) : plan_(&plan) {
  double t = 0.0;
  for (const PlanSegment& seg : plan.segments) {
    const bool transfer = seg.type == PlanSegment::Type::Transfer;
    const double v = transfer ? speeds.transfer_linear : speeds.transit_linear;
    const double w = transfer ? speeds.transfer_angular : speeds.transit_angular;
    starts_.push_back(t);
    std::vector<double> times;
    for (std::size_t i = 0; i < seg.samples.size(); ++i) {
      if (i > 0) {
        const Pose2& a = transfer ? seg.samples[i - 1].object : seg.samples[i - 1].robot;
        const Pose2& b = transfer ? seg.samples[i].object : seg.samples[i].robot;
        t += std::max(planarDistance(a, b) / v, angleDistance(a, b) / w);
      }
      times.push_back(t);
    }
    times_.push_back(std::move(times));
  }
  duration_ = t;
}

PlanState PlanPlayback::at(double t) const {
  PlanState s;
  s.time = std::clamp(t, 0.0, duration_);
  // The last segment that has started; at a boundary the later one (a transit begins where
  // the transfer ended).
  for (std::size_t k = 0; k < plan_->segments.size(); ++k) {
    if (plan_->segments[k].samples.empty()) continue;
    if (s.segment < 0 || starts_[k] <= s.time) s.segment = static_cast<int>(k);
  }
  if (s.segment < 0) return s;
  const PlanSegment& seg = plan_->segments[static_cast<std::size_t>(s.segment)];
  const std::vector<double>& times = times_[static_cast<std::size_t>(s.segment)];
  const auto after = std::upper_bound(times.begin(), times.end(), s.time);
  const std::size_t i =
      after == times.begin() ? 0 : static_cast<std::size_t>(after - times.begin()) - 1;
  s.sample = i;
  const PlanSample& a = seg.samples[i];
  const PlanSample& b = seg.samples[std::min(i + 1, seg.samples.size() - 1)];
  const double span = (i + 1 < times.size()) ? times[i + 1] - times[i] : 0.0;
  const double u = span > 0.0 ? std::clamp((s.time - times[i]) / span, 0.0, 1.0) : 0.0;
  s.object = interpolateLinear(a.object, b.object, u);
  s.robot = interpolateLinear(a.robot, b.robot, u);
  s.holding = seg.type == PlanSegment::Type::Transfer;
  if (s.holding && a.edge && b.edge) s.edge = interpolateLinear(*a.edge, *b.edge, u);
  return s;
}

}  // namespace pivot
