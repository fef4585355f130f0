#include "TraceTimeline.h"

#include <algorithm>
#include <cmath>

namespace pivot::app {

void TraceTimeline::reset(const std::vector<TraceEvent>& trace) {
  marks.clear();
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const TraceEvent& e = trace[i];
    if (e.type == TraceEvent::Type::Phase || e.type == TraceEvent::Type::Regrasp ||
        e.type == TraceEvent::Type::Solution)
      marks.push_back({i + 1, e.type, e.phase});
  }
  events = trace.size();
  from = 0;
  to = std::max<std::size_t>(events, 1);
}

void TraceTimeline::zoom(double factor, std::size_t about) {
  const double lo = static_cast<double>(from), hi = static_cast<double>(to);
  const double at = std::clamp(static_cast<double>(about), lo, hi);
  const double whole = static_cast<double>(std::max<std::size_t>(events, 1));
  const double width = std::clamp((hi - lo) * factor, std::min(20.0, whole), whole);
  // `about` keeps its place on the bar.
  const double u = hi > lo ? (at - lo) / (hi - lo) : 0.5;
  double start = std::clamp(at - u * width, 0.0, whole - width);
  from = static_cast<std::size_t>(std::llround(start));
  to = std::min(static_cast<std::size_t>(std::llround(start + width)), std::max(events, from + 1));
  if (to <= from) to = from + 1;
}

void TraceTimeline::follow(std::size_t count) {
  if (count >= from && count <= to) return;
  const std::size_t width = to - from;
  from = count < from ? count : count - std::min(count, width);
  to = from + width;
  if (to > std::max<std::size_t>(events, 1)) {
    to = std::max<std::size_t>(events, 1);
    from = to - std::min(to, width);
  }
}

std::size_t TraceTimeline::countAt(double u) const {
  const double c =
      static_cast<double>(from) + std::clamp(u, 0.0, 1.0) * static_cast<double>(to - from);
  return std::min(static_cast<std::size_t>(std::llround(c)), events);
}

double TraceTimeline::fractionOf(std::size_t count) const {
  return to > from ? (static_cast<double>(count) - static_cast<double>(from)) /
                         static_cast<double>(to - from)
                   : 0.0;
}

}  // namespace pivot::app
