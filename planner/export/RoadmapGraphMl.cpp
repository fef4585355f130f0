#include "export/RoadmapGraphMl.h"

#include <algorithm>

#include "scene/NumberText.h"
#include "scene/XmlText.h"

namespace pivot {

namespace {

constexpr int kDigits = 9;

std::string nodeId(const RoadmapRef& ref, int index) {
  std::string out =
      ref.kind == RoadmapRef::Kind::Grasp ? "grasp" + std::to_string(ref.grasp) : ref.name();
  return out + "/" + std::to_string(index);
}

const char* roadmapKind(RoadmapRef::Kind kind) {
  switch (kind) {
    case RoadmapRef::Kind::Object:
      return "object";
    case RoadmapRef::Kind::Grasp:
      return "grasp";
    case RoadmapRef::Kind::Regrasp:
      return "regrasp";
    case RoadmapRef::Kind::Walk:
      return "walk";
  }
  return "object";
}

void data(std::string& out, const char* key, const std::string& value) {
  out += "<data key=\"";
  out += key;
  out += "\">";
  out += xmlText(value);
  out += "</data>";
}

void data(std::string& out, const char* key, long long value) {
  data(out, key, std::to_string(value));
}

void data(std::string& out, const char* key, double value) {
  std::string text;
  appendNumber(text, value, kDigits);
  data(out, key, text);
}

void common(std::string& out, const RoadmapRef& ref, std::size_t event) {
  data(out, "roadmap", std::string(roadmapKind(ref.kind)));
  data(out, "grasp", static_cast<long long>(ref.kind == RoadmapRef::Kind::Grasp ? ref.grasp : -1));
  data(out, "event", static_cast<long long>(event));
}

}  // namespace

std::string roadmapGraphMl(const TraceHeader& header, const std::vector<TraceEvent>& events,
                           std::size_t count) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">\n";
  struct Key {
    const char* id;
    const char* domain;
    const char* type;
  };
  // Every element carries every key of its domain (readers such as networkx 2.8 do not fill in
  // a key's default).
  for (const Key& k :
       {Key{"roadmap", "all", "string"}, Key{"grasp", "all", "int"}, Key{"event", "all", "int"},
        Key{"index", "node", "int"}, Key{"kind", "node", "string"}, Key{"x", "node", "double"},
        Key{"y", "node", "double"}, Key{"yaw", "node", "double"}, Key{"word", "edge", "string"},
        Key{"length", "edge", "double"}, Key{"from_grasp", "edge", "int"},
        Key{"to_grasp", "edge", "int"}}) {
    out += "  <key id=\"";
    out += k.id;
    out += "\" for=\"";
    out += k.domain;
    out += "\" attr.name=\"";
    out += k.id;
    out += "\" attr.type=\"";
    out += k.type;
    out += "\"/>\n";
  }
  out += "  <graph id=\"" + xmlText(header.scene) + "\" edgedefault=\"undirected\">\n";

  int edgeNumber = 0;
  const std::size_t n = std::min(count, events.size());
  for (std::size_t i = 0; i < n; ++i) {
    const TraceEvent& e = events[i];
    if (e.type == TraceEvent::Type::Node) {
      out += "    <node id=\"" + nodeId(e.roadmap, e.id) + "\">";
      common(out, e.roadmap, i);
      data(out, "index", static_cast<long long>(e.id));
      data(out, "kind", std::string(nodeKindName(e.kind)));
      data(out, "x", e.q.x);
      data(out, "y", e.q.y);
      data(out, "yaw", e.q.yaw);
      out += "</node>\n";
    } else if (e.type == TraceEvent::Type::Edge || e.type == TraceEvent::Type::Regrasp) {
      const RoadmapRef& ref = e.roadmap;  // a regrasp link's is the regrasp roadmap
      out += "    <edge id=\"e" + std::to_string(edgeNumber++) + "\" source=\"" + nodeId(ref, e.a) +
             "\" target=\"" + nodeId(ref, e.b) + "\">";
      common(out, ref, i);
      const bool regrasp = e.type == TraceEvent::Type::Regrasp;
      data(out, "word", regrasp ? std::string("regrasp") : e.word);
      data(out, "length", e.length);  // a regrasp link's: the walk's
      data(out, "from_grasp", static_cast<long long>(regrasp ? e.from_grasp : -1));
      data(out, "to_grasp", static_cast<long long>(regrasp ? e.to_grasp : -1));
      out += "</edge>\n";
    }
  }
  out += "  </graph>\n</graphml>\n";
  return out;
}

}  // namespace pivot
