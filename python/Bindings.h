#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "collision/CollisionWorld.h"
#include "robot/RobotModel.h"
#include "scene/JsonReader.h"
#include "scene/Scene.h"

namespace pivot::python {

namespace py = pybind11;

/// A JSON value as the Python value json.loads would give.
py::object toPython(const Json& value);

/// The robot model a scene names, found as `pivot motion` finds it; throws InputError naming
/// the scene's robot.model when it cannot.
std::shared_ptr<const RobotModel> sceneRobot(const Scene& scene);

/// Where the project's files (assets, scenes) are: the source tree the module was built from,
/// and <prefix>/share/pivot when it is installed in <prefix>/lib/python3.X/dist-packages.
std::vector<std::filesystem::path> projectDirs();

/// A scene's collision world after checking it as `pivot check` does; throws InputError with
/// one line per error (warnings are not errors).
CollisionWorld checkedWorld(const Scene& scene);

void bindScene(py::module_& m);
void bindPlanning(py::module_& m);
void bindTrace(py::module_& m);
void bindMotion(py::module_& m);
void bindRender(py::module_& m);

}  // namespace pivot::python
