#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "Bindings.h"
#include "trace/TraceJson.h"
#include "trace/TraceReplay.h"

namespace pivot::python {

namespace {

// Roadmap names as the trace writes them: "object", "grasp 0", ..., "regrasp", "walk".
std::vector<std::string> roadmapNames(const RoadmapState& s) {
  std::vector<std::string> names{"object"};
  for (std::size_t g = 0; g < s.grasps.size(); ++g) names.push_back("grasp " + std::to_string(g));
  names.push_back("regrasp");
  names.push_back("walk");
  return names;
}

const Roadmap& roadmapNamed(const RoadmapState& s, const std::string& name) {
  if (name == "object") return s.object;
  if (name == "regrasp") return s.regrasp;
  if (name == "walk") return s.walk;
  for (std::size_t g = 0; g < s.grasps.size(); ++g)
    if (name == "grasp " + std::to_string(g)) return s.grasps[g];
  std::string all;
  for (const std::string& n : roadmapNames(s)) all += (all.empty() ? "" : ", ") + n;
  throw InputError("no roadmap named '" + name + "'; the roadmaps are " + all);
}

py::dict roadmapDict(const Roadmap& r) {
  Eigen::MatrixXd nodes(r.nodeCount(), 3);
  py::list kinds;
  for (int i = 0; i < r.nodeCount(); ++i) {
    const RoadmapNode& n = r.node(i);
    nodes.row(i) << n.q.x, n.q.y, n.q.yaw;
    kinds.append(nodeKindName(n.kind));
  }
  Eigen::MatrixXi edges(r.edgeCount(), 2);
  Eigen::VectorXd lengths(r.edgeCount());
  py::list words;
  for (int i = 0; i < r.edgeCount(); ++i) {
    const RoadmapEdge& e = r.edge(i);
    edges.row(i) << e.a, e.b;
    lengths[i] = e.length;
    words.append(e.word);
  }
  py::dict d;
  d["nodes"] = nodes;
  d["kinds"] = kinds;
  d["edges"] = edges;
  d["lengths"] = lengths;
  d["words"] = words;
  d["components"] = componentCount(r);
  return d;
}

EventFilter filterNamed(const std::string& name) {
  for (const auto& [n, f] : {std::pair{"phase", EventFilter::Phase},
                             {"critical", EventFilter::Critical},
                             {"regrasp", EventFilter::Regrasp},
                             {"solution", EventFilter::Solution},
                             {"any", EventFilter::Any}})
    if (name == n) return f;
  throw InputError("unknown event filter '" + name +
                   "'; the filters are phase, critical, regrasp, solution, any");
}

/// A replay position over a trace that it keeps alive.
struct Cursor {
  std::shared_ptr<const TraceFile> trace;
  TraceCursor cursor;
  explicit Cursor(std::shared_ptr<const TraceFile> t)
      : trace(std::move(t)), cursor(trace->events, trace->header.grasps) {}
};

RoadmapState replayChecked(const TraceFile& t, std::size_t count) {
  try {
    return replay(t.events, count, t.header.grasps);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

}  // namespace

void bindTrace(py::module_& m) {
  py::class_<RoadmapState>(m, "Roadmaps", "Every roadmap as it stood after a prefix of a trace.")
      .def_property_readonly("phase", [](const RoadmapState& s) { return phaseName(s.phase); })
      .def_readonly("solved", &RoadmapState::solved)
      .def_readonly("length", &RoadmapState::length)
      .def_readonly("regrasps", &RoadmapState::regrasps)
      .def_readonly("applied", &RoadmapState::applied, "events applied")
      .def("names", &roadmapNames)
      .def(
          "roadmap",
          [](const RoadmapState& s, const std::string& name) {
            return roadmapDict(roadmapNamed(s, name));
          },
          py::arg("name"),
          "a roadmap by name (names() lists them) as a dict: nodes (N x 3 poses), kinds, edges "
          "(E x 2 node indices), lengths, words, components");

  py::class_<TraceFile, std::shared_ptr<TraceFile>>(
      m, "Trace", "A pivot-trace/1 trace: every roadmap change of a planning run, in order.")
      .def_property_readonly("scene", [](const TraceFile& t) { return t.header.scene; })
      .def_property_readonly("seed", [](const TraceFile& t) { return t.header.seed; })
      .def_property_readonly("grasps", [](const TraceFile& t) { return t.header.grasps; })
      .def_property_readonly("turning_radius",
                             [](const TraceFile& t) { return t.header.turning_radius; })
      .def("__len__", [](const TraceFile& t) { return t.events.size(); })
      .def(
          "event",
          [](const TraceFile& t, std::size_t i) {
            if (i >= t.events.size())
              throw py::index_error("event " + std::to_string(i) + ": the trace has " +
                                    std::to_string(t.events.size()) + " events");
            py::dict d = toPython(traceEventToJson(t.events[i]));
            d["text"] = describeEvent(t.events[i]);
            return d;
          },
          py::arg("index"), "event i as its trace JSON object, plus the debugger's text")
      .def(
          "replay",
          [](const TraceFile& t, std::optional<std::size_t> count) {
            return replayChecked(t, count.value_or(t.events.size()));
          },
          py::arg("count") = py::none(),
          "the roadmaps after the first count events (all by default)")
      .def(
          "cursor", [](std::shared_ptr<TraceFile> t) { return Cursor(std::move(t)); },
          "a position for stepping through the events as the GUI's debugger does")
      .def(
          "save",
          [](const TraceFile& t, const std::filesystem::path& f) {
            saveTrace(t.events, t.header, f);
          },
          py::arg("file"));

  py::class_<Cursor>(m, "TraceCursor",
                     "A replay position: count events applied; steps forward cheaply.")
      .def_property_readonly("count", [](const Cursor& c) { return c.cursor.count(); })
      .def_property_readonly("state", [](const Cursor& c) { return c.cursor.state(); })
      .def_property_readonly(
          "current",
          [](const Cursor& c) -> py::object {
            const TraceEvent* e = c.cursor.current();
            if (!e) return py::none();
            py::dict d = toPython(traceEventToJson(*e));
            d["text"] = describeEvent(*e);
            return d;
          },
          "the latest applied event, or None at the start")
      .def(
          "step", [](Cursor& c) { return c.cursor.step(); }, "one event forward; False at the end")
      .def(
          "back", [](Cursor& c) { return c.cursor.back(); }, "one event back; False at the start")
      .def(
          "seek", [](Cursor& c, std::size_t n) { c.cursor.seek(n); }, py::arg("count"))
      .def(
          "next",
          [](Cursor& c, const std::string& filter) { return c.cursor.next(filterNamed(filter)); },
          py::arg("filter") = "any",
          "to just after the next event of a kind: phase, critical, regrasp, solution, any")
      .def(
          "previous",
          [](Cursor& c, const std::string& filter) {
            return c.cursor.previous(filterNamed(filter));
          },
          py::arg("filter") = "any");

  m.def(
      "load_trace",
      [](const std::filesystem::path& file) {
        return std::make_shared<TraceFile>(loadTrace(file));
      },
      py::arg("file"));
}

}  // namespace pivot::python
