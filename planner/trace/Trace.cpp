#include "trace/Trace.h"

namespace pivot {

std::string RoadmapRef::name() const {
  switch (kind) {
    case Kind::Object:
      return "object";
    case Kind::Grasp:
      return "grasp " + std::to_string(grasp);
    case Kind::Regrasp:
      return "regrasp";
    case Kind::Walk:
      return "walk";
  }
  return "object";
}

const char* phaseName(Phase phase) {
  switch (phase) {
    case Phase::Walk:
      return "walk";
    case Phase::Visibility:
      return "visibility";
    case Phase::Seeding:
      return "seeding";
    case Phase::Diffusion:
      return "diffusion";
    case Phase::Optimization:
      return "optimization";
    case Phase::Done:
      return "done";
  }
  return "walk";
}

void Trace::phase(Phase p, const std::string& why) {
  if (!enabled_) return;
  TraceEvent e;
  e.type = TraceEvent::Type::Phase;
  e.phase = p;
  e.text = why;
  events_.push_back(std::move(e));
}

void Trace::node(const RoadmapRef& roadmap, int id, const Pose2& q, NodeKind kind) {
  if (!enabled_) return;
  TraceEvent e;
  e.type = TraceEvent::Type::Node;
  e.roadmap = roadmap;
  e.id = id;
  e.q = q;
  e.kind = kind;
  events_.push_back(std::move(e));
}

void Trace::edge(const RoadmapRef& roadmap, int id, int a, int b, const std::string& word,
                 double length) {
  if (!enabled_) return;
  TraceEvent e;
  e.type = TraceEvent::Type::Edge;
  e.roadmap = roadmap;
  e.id = id;
  e.a = a;
  e.b = b;
  e.word = word;
  e.length = length;
  events_.push_back(std::move(e));
}

void Trace::regrasp(int id, int a, int b, const Pose2& object, int fromGrasp, int toGrasp,
                    const PlanarPath& walk) {
  if (!enabled_) return;
  TraceEvent e;
  e.type = TraceEvent::Type::Regrasp;
  e.roadmap.kind = RoadmapRef::Kind::Regrasp;  // a regrasp link is an edge of that roadmap
  e.id = id;
  e.a = a;
  e.b = b;
  e.q = object;
  e.from_grasp = fromGrasp;
  e.to_grasp = toGrasp;
  e.length = walk.length();
  e.walk = walk;
  events_.push_back(std::move(e));
}

void Trace::solution(double cost, int regrasps) {
  if (!enabled_) return;
  TraceEvent e;
  e.type = TraceEvent::Type::Solution;
  e.length = cost;
  e.regrasps = regrasps;
  events_.push_back(std::move(e));
}

void Trace::optimize(const std::string& what, double length) {
  if (!enabled_) return;
  TraceEvent e;
  e.type = TraceEvent::Type::Optimize;
  e.text = what;
  e.length = length;
  events_.push_back(std::move(e));
}

}  // namespace pivot
