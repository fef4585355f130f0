#include <cmath>
#include <tuple>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "Bindings.h"
#include "collision/SceneCheck.h"
#include "scene/InputLimits.h"
#include "scene/SceneJson.h"

namespace pivot::python {

namespace {

using PoseTuple = std::tuple<double, double, double>;

PoseTuple toTuple(const Pose2& p) {
  return {p.x, p.y, p.yaw};
}

// A finite pose within the scene's coordinate limit, or InputError naming `what`.
Pose2 toPose(const PoseTuple& t, const std::string& what) {
  const auto [x, y, yaw] = t;
  for (double v : {x, y, yaw})
    if (!std::isfinite(v) || std::abs(v) > limits::kCoordinate)
      throw InputError(what + ": expected finite numbers within " +
                       std::to_string(limits::kCoordinate) + ", got " + std::to_string(v));
  return {x, y, yaw};
}

double positive(double v, const std::string& what) {
  if (!std::isfinite(v) || v <= 0.0 || v > limits::kBodySize)
    throw InputError(what + ": expected a number in (0, " + std::to_string(limits::kBodySize) +
                     "], got " + std::to_string(v));
  return v;
}

Obstacle& named(Scene& s, const std::string& name) {
  for (Obstacle& o : s.obstacles)
    if (o.name == name) return o;
  std::string names;
  for (const Obstacle& o : s.obstacles) names += (names.empty() ? "" : ", ") + o.name;
  throw InputError("no obstacle named '" + name + "'; the scene's obstacles are " +
                   (names.empty() ? std::string("none") : names));
}

void refuseTaken(const Scene& s, const std::string& name) {
  if (name.empty()) throw InputError("an obstacle needs a name");
  for (const Obstacle& o : s.obstacles)
    if (o.name == name) throw InputError("the scene already has an obstacle named '" + name + "'");
}

py::dict obstacleDict(const Obstacle& o) {
  py::dict d;
  d["name"] = o.name;
  if (const auto* box = std::get_if<BoxObstacle>(&o.shape)) {
    d["kind"] = "box";
    d["center"] = py::make_tuple(box->cx, box->cy);
    d["size"] = py::make_tuple(box->sx, box->sy);
    d["height"] = box->height;
    d["yaw"] = box->yaw;
  } else {
    const auto& mesh = std::get<MeshObstacle>(o.shape);
    d["kind"] = "mesh";
    d["file"] = mesh.file;
    d["resolved"] = mesh.resolved.string();
    d["pose"] = toTuple(mesh.pose);
    d["scale"] = mesh.scale;
  }
  return d;
}

}  // namespace

void bindScene(py::module_& m) {
  py::class_<Scene>(m, "Scene",
                    "A pivot-scene/1 scene: the room, the box, the robot, start and goal. Edits "
                    "change this copy; save() writes it.")
      .def_readwrite("name", &Scene::name)
      .def_property_readonly(
          "source", [](const Scene& s) { return s.source.string(); },
          "the file it was read from (relative paths in it resolve from there)")
      .def_property_readonly(
          "bounds",
          [](const Scene& s) {
            return py::make_tuple(s.bounds.xmin, s.bounds.ymin, s.bounds.xmax, s.bounds.ymax);
          },
          "(xmin, ymin, xmax, ymax), m")
      .def_property_readonly(
          "box_size",
          [](const Scene& s) { return py::make_tuple(s.object_sx, s.object_sy, s.object_sz); },
          "the box's (sx, sy, sz), m")
      .def_property(
          "start", [](const Scene& s) { return toTuple(s.start); },
          [](Scene& s, const PoseTuple& p) { s.start = toPose(p, "start"); },
          "the box's start pose (x, y, yaw)")
      .def_property(
          "goal", [](const Scene& s) { return toTuple(s.goal); },
          [](Scene& s, const PoseTuple& p) { s.goal = toPose(p, "goal"); },
          "the box's goal pose (x, y, yaw)")
      .def_property_readonly(
          "grasps",
          [](const Scene& s) {
            std::vector<PoseTuple> out;
            for (const Pose2& g : s.grasps) out.push_back(toTuple(g));
            return out;
          },
          "robot poses in the box's frame, one per grasp")
      .def_property(
          "seed", [](const Scene& s) { return s.planner.seed; },
          [](Scene& s, std::uint64_t seed) { s.planner.seed = seed; }, "planner.seed")
      .def_property(
          "time_limit", [](const Scene& s) { return s.planner.time_limit_s; },
          [](Scene& s, double t) {
            if (!std::isfinite(t) || t <= 0.0 || t > 86400.0)
              throw InputError("time_limit: expected seconds in (0, 86400], got " +
                               std::to_string(t));
            s.planner.time_limit_s = t;
          },
          "planner.time_limit_s, seconds")
      .def_property_readonly(
          "turning_radius", [](const Scene& s) { return s.planner.turning_radius; },
          "planner.turning_radius: the supporting edge's Reeds-Shepp radius, m")
      .def_property_readonly(
          "obstacles",
          [](const Scene& s) {
            py::list out;
            for (const Obstacle& o : s.obstacles) out.append(obstacleDict(o));
            return out;
          },
          "the obstacles as dicts (a copy: edit with add_box, add_mesh, move_obstacle, "
          "remove_obstacle)")
      .def(
          "add_box",
          [](Scene& s, const std::string& name, std::tuple<double, double> center,
             std::tuple<double, double> size, double height, double yaw) {
            refuseTaken(s, name);
            BoxObstacle b;
            const Pose2 c = toPose({std::get<0>(center), std::get<1>(center), yaw}, name);
            b.cx = c.x;
            b.cy = c.y;
            b.yaw = c.yaw;
            b.sx = positive(std::get<0>(size), name + ": size");
            b.sy = positive(std::get<1>(size), name + ": size");
            b.height = positive(height, name + ": height");
            s.obstacles.push_back({name, b, Json::object()});
          },
          py::arg("name"), py::arg("center"), py::arg("size"), py::arg("height") = 1.0,
          py::arg("yaw") = 0.0, "add a box obstacle standing on the floor")
      .def(
          "add_mesh",
          [](Scene& s, const std::string& name, const std::string& file, const PoseTuple& pose,
             double scale) {
            refuseTaken(s, name);
            MeshObstacle mesh;
            mesh.file = file;
            const auto found = resolveScenePath(s, file);
            if (!found)
              throw InputError(name + ": mesh file '" + file +
                               "' not found (looked beside the scene, in the folders above it "
                               "and in the working directory)");
            mesh.resolved = *found;
            mesh.pose = toPose(pose, name + ": pose");
            mesh.scale = positive(scale, name + ": scale");
            s.obstacles.push_back({name, mesh, Json::object()});
          },
          py::arg("name"), py::arg("file"), py::arg("pose") = PoseTuple{0.0, 0.0, 0.0},
          py::arg("scale") = 1.0, "add a mesh obstacle (OBJ, STL, ... read with assimp)")
      .def(
          "move_obstacle",
          [](Scene& s, const std::string& name, double x, double y, std::optional<double> yaw) {
            Obstacle& o = named(s, name);
            if (auto* box = std::get_if<BoxObstacle>(&o.shape)) {
              const Pose2 p = toPose({x, y, yaw.value_or(box->yaw)}, name);
              box->cx = p.x;
              box->cy = p.y;
              box->yaw = p.yaw;
            } else {
              auto& mesh = std::get<MeshObstacle>(o.shape);
              mesh.pose = toPose({x, y, yaw.value_or(mesh.pose.yaw)}, name);
            }
          },
          py::arg("name"), py::arg("x"), py::arg("y"), py::arg("yaw") = py::none(),
          "move an obstacle's centre (a mesh's pose) to (x, y), and turn it to yaw if given")
      .def(
          "remove_obstacle",
          [](Scene& s, const std::string& name) {
            const Obstacle& o = named(s, name);
            s.obstacles.erase(s.obstacles.begin() + (&o - s.obstacles.data()));
          },
          py::arg("name"))
      .def(
          "check",
          [](const Scene& s) {
            const CollisionWorld world(s);
            py::list out;
            for (const SceneProblem& p : checkScene(s, world)) {
              py::dict d;
              d["error"] = p.error;
              d["path"] = p.path;
              d["message"] = p.message;
              d["text"] = p.format(s);
              out.append(d);
            }
            return out;
          },
          "what `pivot check` finds: dicts of error (False for a warning), path, message and "
          "the line it prints; empty when the scene can be planned")
      .def(
          "save", [](const Scene& s, const std::filesystem::path& file) { saveScene(s, file); },
          py::arg("file"), "write the scene atomically, with every unknown field it was read with")
      .def("to_json", [](const Scene& s) { return dumpJson(sceneToJson(s), 2); })
      .def("copy", [](const Scene& s) { return Scene(s); })
      .def("__repr__", [](const Scene& s) {
        return "<pivot.Scene '" + s.name + "', " + std::to_string(s.obstacles.size()) +
               " obstacles>";
      });

  m.def(
      "load_scene", [](const std::filesystem::path& file) { return loadScene(file); },
      py::arg("file"),
      "read a pivot-scene/1 file; pivot.InputError names the file, the JSON path and the "
      "problem");
}

}  // namespace pivot::python
