// The Python module `pivot`: scenes, planning, validation, traces, whole-body motion and
// headless pictures, with results as NumPy arrays. docs/python.md documents it.
#include <dlfcn.h>

#include <pybind11/pybind11.h>

#include "Bindings.h"
#include "collision/SceneCheck.h"
#include "robot/SceneRobot.h"
#include "scene/SceneJson.h"

namespace pivot::python {

py::object toPython(const Json& value) {
  return py::module_::import("json").attr("loads")(dumpJson(value));
}

std::shared_ptr<const RobotModel> sceneRobot(const Scene& scene) {
  return std::make_shared<const RobotModel>(loadSceneRobot(scene));
}

std::vector<std::filesystem::path> projectDirs() {
  std::vector<std::filesystem::path> dirs{PIVOT_SOURCE_DIR};
  Dl_info info;
  if (::dladdr(reinterpret_cast<void*>(&projectDirs), &info) != 0 && info.dli_fname)
    dirs.push_back(std::filesystem::path(info.dli_fname)
                       .parent_path()
                       .parent_path()
                       .parent_path()
                       .parent_path() /
                   "share" / "pivot");
  return dirs;
}

CollisionWorld checkedWorld(const Scene& scene) {
  CollisionWorld world(scene);
  std::string errors;
  for (const SceneProblem& p : checkScene(scene, world))
    if (p.error) errors += (errors.empty() ? "" : "\n") + p.format(scene);
  if (!errors.empty()) throw InputError(errors);
  return world;
}

}  // namespace pivot::python

PYBIND11_MODULE(pivot, m) {
  using namespace pivot::python;
  m.doc() =
      "Pivot: regrasp planning for pivoting manipulation by a humanoid robot. Load a scene, "
      "plan, validate, step the planner's trace, make HRP-2's whole-body motion and draw it "
      "headless; results come as NumPy arrays.";
  m.attr("__version__") = PIVOT_VERSION;
  // Bad input of every kind (files, fields, names, values) with the command line's message.
  py::register_exception<pivot::InputError>(m, "InputError", PyExc_ValueError);
  bindScene(m);
  bindPlanning(m);
  bindTrace(m);
  bindMotion(m);
  bindRender(m);
}
