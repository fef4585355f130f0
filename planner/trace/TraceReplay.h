#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "roadmap/Roadmap.h"
#include "trace/Trace.h"

namespace pivot {

/// Every roadmap and the planner's progress as they stood after some prefix of a trace.
struct RoadmapState {
  RoadmapState() = default;
  explicit RoadmapState(int graspCount) : grasps(static_cast<std::size_t>(graspCount)) {}

  Phase phase = Phase::Walk;  ///< the phase running (the first one before any phase event)
  std::vector<Roadmap> grasps;
  Roadmap object, regrasp, walk;
  std::vector<PlanarPath> regraspWalks;  ///< the walk of each regrasp roadmap edge
  bool solved = false;                   ///< a solution event was applied
  double length = 0.0;       ///< of the latest solution, or of the plan the optimizer left
  int regrasps = 0;          ///< of the latest solution
  int optimizations = 0;     ///< optimize events applied
  std::string optimization;  ///< what the latest optimize event did
  std::size_t applied = 0;   ///< events applied

  /// The roadmap an event names; its grasp must be below grasps.size().
  Roadmap& roadmap(const RoadmapRef& ref);
  const Roadmap& roadmap(const RoadmapRef& ref) const;
};

/// Applies one event. Throws std::invalid_argument when the event does not fit the state (a
/// node id that is not the roadmap's next, an edge to a missing node, a grasp out of range):
/// loaded traces are checked by parseTrace, so this catches only a planner writing a bad trace.
void applyEvent(RoadmapState& state, const TraceEvent& event);

/// The state after the first `count` events (all of them when count exceeds their number):
/// what the viewer shows when event count - 1 is the latest. O(count).
RoadmapState replay(const std::vector<TraceEvent>& events, std::size_t count, int graspCount);

/// Number of connected components of a roadmap (one per node that no edge joins to another).
int componentCount(const Roadmap& roadmap);

/// Which events the step-through debugger jumps between.
enum class EventFilter : std::uint8_t {
  Phase,     ///< phase changes
  Critical,  ///< critical nodes added to any roadmap
  Regrasp,   ///< regrasp links
  Solution,  ///< solutions found
  Any,       ///< every event
};

bool matches(const TraceEvent& event, EventFilter filter);

/// Positions lie between events: position p has events 0 .. p-1 applied (a replay count).
/// nextEvent gives the first matching event at index >= from, previousEvent the last matching
/// event at index < from. With the viewer at count c, the next stop is nextEvent(events, c) and
/// the previous one previousEvent(events, c - 1); showing event i means replaying i + 1 events.
std::optional<std::size_t> nextEvent(const std::vector<TraceEvent>& events, std::size_t from,
                                     EventFilter filter);
std::optional<std::size_t> previousEvent(const std::vector<TraceEvent>& events, std::size_t from,
                                         EventFilter filter);

/// The event in words for the GUI panel, e.g.
/// "node 12 added to grasp 2 roadmap at (3.10, 1.50, 0.00): critical".
std::string describeEvent(const TraceEvent& event);

/// A replay position that moves forward by applying the events in between and rebuilds from
/// the start only when it moves backward. The events must outlive the cursor; they may grow
/// (a live planner's trace) between calls, but not during one.
class TraceCursor {
 public:
  TraceCursor(const std::vector<TraceEvent>& events, int graspCount);

  /// Moves to the state after the first `count` events (clamped to the events there are).
  const RoadmapState& seek(std::size_t count);
  /// One event forward or back; false at the end or the start.
  bool step();
  bool back();
  /// Moves to show the next (previous) event that matches, i.e. to just after it; false, and
  /// no move, when there is none.
  bool next(EventFilter filter);
  bool previous(EventFilter filter);

  std::size_t count() const { return state_.applied; }
  const RoadmapState& state() const { return state_; }
  /// The latest applied event, or null at the start.
  const TraceEvent* current() const;

 private:
  const std::vector<TraceEvent>* events_;
  int graspCount_;
  RoadmapState state_;
};

}  // namespace pivot
