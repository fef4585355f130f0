#include "plan/Plan.h"

namespace pivot {

int Plan::regrasps() const {
  int n = 0;
  for (const PlanSegment& s : segments) n += s.type == PlanSegment::Type::Transit ? 1 : 0;
  return n;
}

PlanLengths planLengths(const Plan& plan) {
  PlanLengths out;
  for (const PlanSegment& seg : plan.segments) {
    const bool transfer = seg.type == PlanSegment::Type::Transfer;
    for (std::size_t k = 1; k < seg.samples.size(); ++k)
      (transfer ? out.box_m : out.walk_m) +=
          transfer ? planarDistance(seg.samples[k - 1].object, seg.samples[k].object)
                   : planarDistance(seg.samples[k - 1].robot, seg.samples[k].robot);
  }
  return out;
}

}  // namespace pivot
