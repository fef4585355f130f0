#include "trace/TraceJson.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "scene/AtomicFile.h"
#include "scene/InputLimits.h"

namespace pivot {

namespace {

const char* typeName(TraceEvent::Type type) {
  switch (type) {
    case TraceEvent::Type::Phase:
      return "phase";
    case TraceEvent::Type::Node:
      return "node";
    case TraceEvent::Type::Edge:
      return "edge";
    case TraceEvent::Type::Regrasp:
      return "regrasp";
    case TraceEvent::Type::Solution:
      return "solution";
    case TraceEvent::Type::Optimize:
      return "optimize";
  }
  return "phase";
}

int readIndex(const JsonReader& r) {
  const std::int64_t v = r.integer();
  if (v < 0 || v > std::numeric_limits<int>::max())
    r.fail("must be an index >= 0, got " + describeJson(r.value()));
  return static_cast<int>(v);
}

int readGrasp(const JsonReader& r, int grasps) {
  const int g = readIndex(r);
  if (g >= grasps)
    r.fail("grasp " + std::to_string(g) + " does not exist: the trace has " +
           std::to_string(grasps) + " grasps");
  return g;
}

TraceEvent::Type readType(const JsonReader& r) {
  const std::string s = r.string();
  for (auto t : {TraceEvent::Type::Phase, TraceEvent::Type::Node, TraceEvent::Type::Edge,
                 TraceEvent::Type::Regrasp, TraceEvent::Type::Solution, TraceEvent::Type::Optimize})
    if (s == typeName(t)) return t;
  r.fail("unknown event type " + describeJson(r.value()) +
         ", expected \"phase\", \"node\", \"edge\", \"regrasp\", \"solution\" or \"optimize\"");
}

Phase readPhase(const JsonReader& r) {
  const std::string s = r.string();
  for (int i = 0; i <= static_cast<int>(Phase::Done); ++i)
    if (s == phaseName(static_cast<Phase>(i))) return static_cast<Phase>(i);
  r.fail("unknown phase " + describeJson(r.value()) +
         ", expected walk, visibility, seeding, diffusion, optimization or done");
}

NodeKind readKind(const JsonReader& r) {
  const std::string s = r.string();
  std::string known;
  for (int i = 0; i <= static_cast<int>(NodeKind::Walk); ++i) {
    const char* name = nodeKindName(static_cast<NodeKind>(i));
    if (s == name) return static_cast<NodeKind>(i);
    known += (i == 0 ? "" : ", ") + std::string(name);
  }
  r.fail("unknown node kind " + describeJson(r.value()) + ", expected one of " + known);
}

RoadmapRef readRoadmap(const JsonReader& r, int grasps) {
  const std::string s = r.string();
  RoadmapRef ref;
  if (s == "object") return ref;
  if (s == "regrasp") return {RoadmapRef::Kind::Regrasp, 0};
  if (s == "walk") return {RoadmapRef::Kind::Walk, 0};
  const std::string prefix = "grasp ";
  if (s.rfind(prefix, 0) == 0 && s.size() > prefix.size() && s.size() <= prefix.size() + 7 &&
      s.find_first_not_of("0123456789", prefix.size()) == std::string::npos) {
    ref = {RoadmapRef::Kind::Grasp, std::stoi(s.substr(prefix.size()))};
    // Only the spelling name() writes, so a file saved again is the same text.
    if (ref.name() == s) {
      if (ref.grasp >= grasps)
        r.fail("\"" + s + "\" does not exist: the trace has " + std::to_string(grasps) + " grasps");
      return ref;
    }
  }
  r.fail("unknown roadmap " + describeJson(r.value()) +
         ", expected \"object\", \"grasp <index>\", \"regrasp\" or \"walk\"");
}

// Node and edge counts of every roadmap so far, to check each event against what exists.
class RoadmapCounts {
 public:
  explicit RoadmapCounts(int grasps)
      : nodes_(3 + static_cast<std::size_t>(grasps), 0), edges_(nodes_.size(), 0) {}

  void addNode(const RoadmapRef& ref, const JsonReader& id, int value, const Pose2& q) {
    int& n = nodes_[slot(ref)];
    if (value != n)
      id.fail("node " + std::to_string(value) + " added to the " + ref.name() +
              " roadmap, which has " + std::to_string(n) + " nodes: expected id " +
              std::to_string(n));
    ++n;
    if (ref.kind == RoadmapRef::Kind::Regrasp) regraspPoses_.push_back(q);
  }

  /// A regrasp link's walk must join its nodes' robot poses, as the viewer draws it between
  /// them (the nodes exist: addEdge checked them first).
  void checkWalk(const JsonReader& walk, const PlanarPath& path, int a, int b) const {
    for (const auto& [end, node, what] :
         {std::tuple{path.start(), a, "start"}, {path.end(), b, "end"}}) {
      const Pose2& q = regraspPoses_[static_cast<std::size_t>(node)];
      if (planarDistance(end, q) > 1e-6)
        walk.fail(std::string("its ") + what + " is not the pose of regrasp node " +
                  std::to_string(node) + " " + describeJson(poseJson(q)));
    }
  }

  void addEdge(const RoadmapRef& ref, const JsonReader& id, int value, const JsonReader& a, int va,
               const JsonReader& b, int vb) {
    const int n = nodes_[slot(ref)];
    for (auto [r, v] : {std::pair<const JsonReader*, int>{&a, va}, {&b, vb}})
      if (v >= n)
        r->fail("node " + std::to_string(v) + " does not exist yet: the " + ref.name() +
                " roadmap has " + std::to_string(n) + " nodes");
    int& m = edges_[slot(ref)];
    if (value != m)
      id.fail("edge " + std::to_string(value) + " added to the " + ref.name() +
              " roadmap, which has " + std::to_string(m) + " edges: expected id " +
              std::to_string(m));
    ++m;
  }

 private:
  static std::size_t slot(const RoadmapRef& ref) {
    switch (ref.kind) {
      case RoadmapRef::Kind::Object:
        return 0;
      case RoadmapRef::Kind::Regrasp:
        return 1;
      case RoadmapRef::Kind::Walk:
        return 2;
      case RoadmapRef::Kind::Grasp:
        break;
    }
    return 3 + static_cast<std::size_t>(ref.grasp);
  }

  std::vector<int> nodes_;
  std::vector<int> edges_;
  std::vector<Pose2> regraspPoses_;
};

// A walk as {"start": pose, "radius": r, "pieces": [["L+", 0.52], ["S-", 0.3],
// ["I", 0.4, [dx, dy, dyaw]]]}: exactly the path the planner checked, so it draws as walked.
Json walkJson(const PlanarPath& walk) {
  Json pieces = Json::array();
  for (const PathPiece& p : walk.pieces()) {
    if (p.kind == PathPiece::Kind::Linear) {
      pieces.push_back(Json::array({"I", p.length, poseJson(p.delta)}));
      continue;
    }
    const char* letter = p.kind == PathPiece::Kind::Left    ? "L"
                         : p.kind == PathPiece::Kind::Right ? "R"
                                                            : "S";
    pieces.push_back(Json::array({std::string(letter) + (p.forward ? "+" : "-"), p.length}));
  }
  Json j = Json::object();
  j["start"] = poseJson(walk.start());
  j["radius"] = walk.radius();
  j["pieces"] = std::move(pieces);
  return j;
}

PlanarPath readWalk(const JsonReader& r) {
  r.expectObject();
  const double radius =
      r.at("radius").inRange(limits::kMinTurningRadius, limits::kMaxTurningRadius);
  PlanarPath walk(readPose(r.at("start")), radius);
  const JsonReader pieces = r.at("pieces");
  const std::size_t count = pieces.expectArrayOfAtMost(limits::kWalkPieces, "pieces");
  for (std::size_t i = 0; i < count; ++i) {
    const JsonReader p = pieces.at(i);
    p.expectArray();
    const std::string word = p.at(0).string();
    PathPiece piece;
    piece.length = p.at(1).nonNegative();
    if (word == "I") {
      p.expectArray(3);
      piece.kind = PathPiece::Kind::Linear;
      piece.delta = readPose(p.at(2));
    } else if (word.size() == 2 && std::string("LSR").find(word[0]) != std::string::npos &&
               (word[1] == '+' || word[1] == '-')) {
      piece.kind = word[0] == 'L'   ? PathPiece::Kind::Left
                   : word[0] == 'R' ? PathPiece::Kind::Right
                                    : PathPiece::Kind::Straight;
      piece.forward = word[1] == '+';
      p.expectArray(2);
    } else {
      p.at(0).fail("unknown path piece " + describeJson(p.at(0).value()) +
                   ", expected \"L+\", \"L-\", \"S+\", \"S-\", \"R+\", \"R-\" or \"I\"");
    }
    walk.append(piece);
  }
  return walk;
}

TraceEvent readEvent(const JsonReader& r, int grasps, RoadmapCounts& counts) {
  r.expectObject();
  TraceEvent e;
  e.type = readType(r.at("type"));
  switch (e.type) {
    case TraceEvent::Type::Phase:
      e.phase = readPhase(r.at("phase"));
      if (r.has("text")) e.text = r.at("text").string();
      break;
    case TraceEvent::Type::Node: {
      e.roadmap = readRoadmap(r.at("roadmap"), grasps);
      const JsonReader id = r.at("id");
      e.id = readIndex(id);
      e.q = readPose(r.at("q"));
      e.kind = readKind(r.at("kind"));
      counts.addNode(e.roadmap, id, e.id, e.q);
      break;
    }
    case TraceEvent::Type::Edge:
    case TraceEvent::Type::Regrasp: {
      if (e.type == TraceEvent::Type::Edge)
        e.roadmap = readRoadmap(r.at("roadmap"), grasps);
      else
        e.roadmap.kind = RoadmapRef::Kind::Regrasp;
      const JsonReader id = r.at("id"), a = r.at("a"), b = r.at("b");
      e.id = readIndex(id);
      e.a = readIndex(a);
      e.b = readIndex(b);
      if (e.type == TraceEvent::Type::Edge) {
        e.word = r.at("word").string();
      } else {
        e.q = readPose(r.at("q"));
        e.from_grasp = readGrasp(r.at("from_grasp"), grasps);
        e.to_grasp = readGrasp(r.at("to_grasp"), grasps);
        e.walk = readWalk(r.at("walk"));
      }
      e.length = r.at("length").nonNegative();
      if (e.type == TraceEvent::Type::Regrasp &&
          std::abs(e.length - e.walk.length()) > 1e-9 * std::max(1.0, e.length))
        r.at("length").fail("the walk is " + describeJson(e.walk.length()) + " m long, not " +
                            describeJson(e.length));
      counts.addEdge(e.roadmap, id, e.id, a, e.a, b, e.b);
      if (e.type == TraceEvent::Type::Regrasp) counts.checkWalk(r.at("walk"), e.walk, e.a, e.b);
      break;
    }
    case TraceEvent::Type::Solution: {
      e.length = r.at("length").nonNegative();
      const JsonReader n = r.at("regrasps");
      e.regrasps = readIndex(n);
      break;
    }
    case TraceEvent::Type::Optimize:
      e.text = r.at("text").string();
      e.length = r.at("length").nonNegative();
      break;
  }
  return e;
}

}  // namespace

Json traceEventToJson(const TraceEvent& e) {
  Json j = Json::object();
  j["type"] = typeName(e.type);
  switch (e.type) {
    case TraceEvent::Type::Phase:
      j["phase"] = phaseName(e.phase);
      if (!e.text.empty()) j["text"] = e.text;
      break;
    case TraceEvent::Type::Node:
      j["roadmap"] = e.roadmap.name();
      j["id"] = e.id;
      j["q"] = poseJson(e.q);
      j["kind"] = nodeKindName(e.kind);
      break;
    case TraceEvent::Type::Edge:
      j["roadmap"] = e.roadmap.name();
      j["id"] = e.id;
      j["a"] = e.a;
      j["b"] = e.b;
      j["word"] = e.word;
      j["length"] = e.length;
      break;
    case TraceEvent::Type::Regrasp:
      j["id"] = e.id;
      j["a"] = e.a;
      j["b"] = e.b;
      j["q"] = poseJson(e.q);
      j["from_grasp"] = e.from_grasp;
      j["to_grasp"] = e.to_grasp;
      j["length"] = e.length;
      j["walk"] = walkJson(e.walk);
      break;
    case TraceEvent::Type::Solution:
      j["length"] = e.length;
      j["regrasps"] = e.regrasps;
      break;
    case TraceEvent::Type::Optimize:
      j["text"] = e.text;
      j["length"] = e.length;
      break;
  }
  return j;
}

std::string traceToText(const std::vector<TraceEvent>& events, const TraceHeader& header) {
  // Header fields one per line and one event per line: a trace of thousands of events stays
  // readable and diffable, and a reader can grep it.
  std::string out = "{\n";
  out += "  \"format\": " + dumpJson(kTraceFormat) + ",\n";
  out += "  \"scene\": " + dumpJson(header.scene) + ",\n";
  out += "  \"seed\": " + dumpJson(header.seed) + ",\n";
  out += "  \"grasps\": " + dumpJson(header.grasps) + ",\n";
  out += "  \"turning_radius\": " + dumpJson(header.turning_radius) + ",\n";
  out += "  \"events\": [";
  for (std::size_t i = 0; i < events.size(); ++i) {
    out += i == 0 ? "\n    " : ",\n    ";
    out += dumpJson(traceEventToJson(events[i]));
  }
  out += events.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

std::string traceToText(const Trace& trace, const TraceHeader& header) {
  return traceToText(trace.events(), header);
}

void saveTrace(const std::vector<TraceEvent>& events, const TraceHeader& header,
               const std::filesystem::path& file) {
  writeFileAtomically(file, traceToText(events, header));
}

void saveTrace(const Trace& trace, const TraceHeader& header, const std::filesystem::path& file) {
  saveTrace(trace.events(), header, file);
}

TraceFile loadTrace(const std::filesystem::path& file) {
  return parseTrace(parseJsonFile(file), file.string());
}

TraceFile parseTrace(const Json& doc, const std::string& file) {
  const JsonReader root(doc, file);
  root.expectObject();
  if (!root.has("format")) root.fail("missing \"format\": expected \"pivot-trace/1\"");
  const JsonReader format = root.at("format");
  if (!format.value().is_string() || format.string() != kTraceFormat)
    format.fail("unknown format " + describeJson(format.value()) + ", expected \"" + kTraceFormat +
                "\"");

  TraceFile out;
  out.header.scene = root.at("scene").string();
  out.header.seed = root.at("seed").unsignedInteger();
  const JsonReader grasps = root.at("grasps");
  const std::int64_t g = grasps.integer();
  if (g < 0 || g > static_cast<std::int64_t>(limits::kGrasps))
    grasps.fail("must be a number of grasps >= 0, got " + describeJson(grasps.value()));
  out.header.grasps = static_cast<int>(g);
  out.header.turning_radius =
      root.at("turning_radius").inRange(limits::kMinTurningRadius, limits::kMaxTurningRadius);

  const JsonReader events = root.at("events");
  const std::size_t n = events.expectArrayOfAtMost(limits::kTraceEvents, "events");
  out.events.reserve(n);
  RoadmapCounts counts(out.header.grasps);
  for (std::size_t i = 0; i < n; ++i)
    out.events.push_back(readEvent(events.at(i), out.header.grasps, counts));
  return out;
}

}  // namespace pivot
