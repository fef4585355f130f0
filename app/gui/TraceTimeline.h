#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "trace/Trace.h"

namespace pivot::app {

/// The debugger's trace timeline: a bar over a range of the trace's events that can be zoomed
/// into (so one pixel is one event or less even on a 30,000-event trace), with the phases as
/// coloured bands, regrasp links as ticks, solutions as tall marks and the present as a line.
struct TraceTimeline {
  /// The marks of a trace, found once per trace.
  struct Mark {
    std::size_t event = 0;  ///< the count of events applied once it is: its index + 1
    TraceEvent::Type type = TraceEvent::Type::Phase;
    Phase phase = Phase::Walk;
  };
  std::vector<Mark> marks;
  std::size_t events = 0;
  /// The range shown, in counts of applied events: [from, to], to > from.
  std::size_t from = 0, to = 0;

  /// Takes a new trace: its marks, the whole of it shown.
  void reset(const std::vector<TraceEvent>& trace);
  /// Zooms by `factor` (< 1 in, > 1 out) keeping `about` where it is; at least 20 events shown.
  void zoom(double factor, std::size_t about);
  /// Moves the range so that `count` is inside it, keeping its width.
  void follow(std::size_t count);
  /// The count at a fraction `u` (0 to 1) of the bar, and the fraction of a count.
  std::size_t countAt(double u) const;
  double fractionOf(std::size_t count) const;
};

}  // namespace pivot::app
