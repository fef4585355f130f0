#include "trace/TraceReplay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pivot {

namespace {

// Two decimals; tiny negatives print as 0.00, not -0.00.
std::string fixed(double v) {
  if (std::abs(v) < 0.005) v = 0.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string pose(const Pose2& q) {
  // Appended piece by piece: "(" + std::string trips GCC 12's false -Wrestrict (bug 105329).
  std::string out = "(";
  out += fixed(q.x);
  out += ", ";
  out += fixed(q.y);
  out += ", ";
  out += fixed(q.yaw);
  out += ")";
  return out;
}

[[noreturn]] void reject(const RoadmapState& state, const TraceEvent& event,
                         const std::string& why) {
  throw std::invalid_argument("trace event " + std::to_string(state.applied) + " (" +
                              describeEvent(event) + "): " + why);
}

Roadmap& target(RoadmapState& state, const TraceEvent& event) {
  if (event.roadmap.kind == RoadmapRef::Kind::Grasp &&
      (event.roadmap.grasp < 0 ||
       static_cast<std::size_t>(event.roadmap.grasp) >= state.grasps.size()))
    reject(state, event, "there are " + std::to_string(state.grasps.size()) + " grasp roadmaps");
  return state.roadmap(event.roadmap);
}

void addEdge(RoadmapState& state, const TraceEvent& event, Roadmap& roadmap,
             const std::string& word) {
  for (int v : {event.a, event.b})
    if (v < 0 || v >= roadmap.nodeCount())
      reject(state, event,
             "node " + std::to_string(v) + " does not exist: the " + event.roadmap.name() +
                 " roadmap has " + std::to_string(roadmap.nodeCount()) + " nodes");
  if (event.id != roadmap.edgeCount())
    reject(state, event, "expected edge id " + std::to_string(roadmap.edgeCount()));
  roadmap.addEdge(event.a, event.b, event.length, word);
}

}  // namespace

Roadmap& RoadmapState::roadmap(const RoadmapRef& ref) {
  switch (ref.kind) {
    case RoadmapRef::Kind::Object:
      return object;
    case RoadmapRef::Kind::Grasp:
      return grasps[static_cast<std::size_t>(ref.grasp)];
    case RoadmapRef::Kind::Regrasp:
      return regrasp;
    case RoadmapRef::Kind::Walk:
      return walk;
  }
  return object;
}

const Roadmap& RoadmapState::roadmap(const RoadmapRef& ref) const {
  return const_cast<RoadmapState&>(*this).roadmap(ref);
}

void applyEvent(RoadmapState& state, const TraceEvent& event) {
  switch (event.type) {
    case TraceEvent::Type::Phase:
      state.phase = event.phase;
      break;
    case TraceEvent::Type::Node: {
      Roadmap& roadmap = target(state, event);
      if (event.id != roadmap.nodeCount())
        reject(state, event, "expected node id " + std::to_string(roadmap.nodeCount()));
      roadmap.addNode(event.q, event.kind);
      break;
    }
    case TraceEvent::Type::Edge:
      addEdge(state, event, target(state, event), event.word);
      break;
    case TraceEvent::Type::Regrasp:
      // The link is a regrasp roadmap edge whatever `roadmap` says; its steering is a walk.
      addEdge(state, event, state.regrasp, "walk");
      // The walk must join the link's two robot poses, or the viewer would draw a lie.
      if (planarDistance(event.walk.start(), state.regrasp.node(event.a).q) > 1e-6 ||
          planarDistance(event.walk.end(), state.regrasp.node(event.b).q) > 1e-6)
        reject(state, event,
               "its walk does not join the poses of regrasp nodes " + std::to_string(event.a) +
                   " and " + std::to_string(event.b));
      state.regraspWalks.push_back(event.walk);
      break;
    case TraceEvent::Type::Solution:
      state.solved = true;
      state.length = event.length;
      state.regrasps = event.regrasps;
      break;
    case TraceEvent::Type::Optimize:
      ++state.optimizations;
      state.optimization = event.text;
      state.length = event.length;
      break;
  }
  ++state.applied;
}

RoadmapState replay(const std::vector<TraceEvent>& events, std::size_t count, int graspCount) {
  RoadmapState state(graspCount);
  count = std::min(count, events.size());
  for (std::size_t i = 0; i < count; ++i) applyEvent(state, events[i]);
  return state;
}

int componentCount(const Roadmap& roadmap) {
  int n = 0;
  for (int i = 0; i < roadmap.nodeCount(); ++i) n += roadmap.component(i) == i ? 1 : 0;
  return n;
}

bool matches(const TraceEvent& event, EventFilter filter) {
  switch (filter) {
    case EventFilter::Phase:
      return event.type == TraceEvent::Type::Phase;
    case EventFilter::Critical:
      return event.type == TraceEvent::Type::Node && event.kind == NodeKind::Critical;
    case EventFilter::Regrasp:
      return event.type == TraceEvent::Type::Regrasp;
    case EventFilter::Solution:
      return event.type == TraceEvent::Type::Solution;
    case EventFilter::Any:
      return true;
  }
  return false;
}

std::optional<std::size_t> nextEvent(const std::vector<TraceEvent>& events, std::size_t from,
                                     EventFilter filter) {
  for (std::size_t i = from; i < events.size(); ++i)
    if (matches(events[i], filter)) return i;
  return std::nullopt;
}

std::optional<std::size_t> previousEvent(const std::vector<TraceEvent>& events, std::size_t from,
                                         EventFilter filter) {
  for (std::size_t i = std::min(from, events.size()); i > 0; --i)
    if (matches(events[i - 1], filter)) return i - 1;
  return std::nullopt;
}

std::string describeEvent(const TraceEvent& e) {
  switch (e.type) {
    case TraceEvent::Type::Phase:
      if (e.phase == Phase::Done) return "planning done";
      return std::string("phase ") + phaseName(e.phase) + " begins" +
             (e.text.empty() ? "" : " (" + e.text + ")");
    case TraceEvent::Type::Node:
      return "node " + std::to_string(e.id) + " added to " + e.roadmap.name() + " roadmap at " +
             pose(e.q) + ": " + nodeKindName(e.kind);
    case TraceEvent::Type::Edge:
      return "edge " + std::to_string(e.id) + " added to " + e.roadmap.name() +
             " roadmap between nodes " + std::to_string(e.a) + " and " + std::to_string(e.b) +
             ": " + (e.word.empty() ? "" : e.word + ", ") + "length " + fixed(e.length) + " m";
    case TraceEvent::Type::Regrasp:
      return "regrasp link " + std::to_string(e.id) + " between regrasp nodes " +
             std::to_string(e.a) + " and " + std::to_string(e.b) + ": walk from grasp " +
             std::to_string(e.from_grasp) + " to grasp " + std::to_string(e.to_grasp) +
             " around the box at " + pose(e.q) + ", a walk of " + fixed(e.length) + " m";
    case TraceEvent::Type::Solution:
      return "solution found: cost " + fixed(e.length) + " s, " + std::to_string(e.regrasps) +
             (e.regrasps == 1 ? " regrasp" : " regrasps");
    case TraceEvent::Type::Optimize:
      return "optimization: " + e.text + "; plan length now " + fixed(e.length) +
             " m (box path + walks)";
  }
  return "";
}

TraceCursor::TraceCursor(const std::vector<TraceEvent>& events, int graspCount)
    : events_(&events), graspCount_(graspCount), state_(graspCount) {}

const RoadmapState& TraceCursor::seek(std::size_t count) {
  count = std::min(count, events_->size());
  // Roadmaps only grow, so going back means building them again from the first event.
  if (count < state_.applied) state_ = RoadmapState(graspCount_);
  while (state_.applied < count) applyEvent(state_, (*events_)[state_.applied]);
  return state_;
}

bool TraceCursor::step() {
  if (state_.applied >= events_->size()) return false;
  seek(state_.applied + 1);
  return true;
}

bool TraceCursor::back() {
  if (state_.applied == 0) return false;
  seek(state_.applied - 1);
  return true;
}

bool TraceCursor::next(EventFilter filter) {
  const auto i = nextEvent(*events_, state_.applied, filter);
  if (!i) return false;
  seek(*i + 1);
  return true;
}

bool TraceCursor::previous(EventFilter filter) {
  if (state_.applied == 0) return false;
  const auto i = previousEvent(*events_, state_.applied - 1, filter);
  if (!i) return false;
  seek(*i + 1);
  return true;
}

const TraceEvent* TraceCursor::current() const {
  return state_.applied == 0 ? nullptr : &(*events_)[state_.applied - 1];
}

}  // namespace pivot
