#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "Bindings.h"
#include "MotionHandle.h"
#include "PlanHandle.h"
#include "plan/PlanPlayback.h"
#include "plan/PlanValidator.h"
#include "render/OffscreenView.h"

namespace pivot::python {

void bindRender(py::module_& m) {
  m.def(
      "render",
      [](const Scene& scene, const PlanHandle* plan, std::shared_ptr<TraceFile> trace,
         std::optional<std::size_t> events, const MotionHandle* motion, std::optional<double> time,
         const std::string& camera, std::tuple<int, int> size, const std::string& layers) {
        render::OffscreenView view;
        view.size = {std::get<0>(size), std::get<1>(size)};
        if (view.size.width < 1 || view.size.height < 1 || view.size.width > 16384 ||
            view.size.height > 16384)
          throw InputError("size: expected (width, height) from 1 to 16384 pixels");
        if (camera != "top" && camera != "perspective")
          throw InputError("camera: expected top or perspective, got '" + camera + "'");
        view.perspective = camera == "perspective";
        if (layers != "default") {
          std::string error;
          const auto parsed = render::parseLayers(layers, error);
          if (!parsed) throw InputError("layers: " + error);
          view.layers = *parsed;
        }
        if (events && !trace) throw InputError("events: needs a trace");
        if (time && !plan && !motion) throw InputError("time: needs a plan or a motion");
        if (plan)
          if (const auto why = planMismatch(scene, plan->plan)) throw InputError("plan: " + *why);
        if (time) {
          const double duration =
              motion ? (motion->motion.frames.empty() ? 0.0 : motion->motion.frames.back().t)
                     : PlanPlayback(plan->plan).duration();
          if (!(*time >= 0.0 && *time <= duration))
            throw InputError("time: " + std::to_string(*time) + " s is outside [0, " +
                             std::to_string(duration) + "]");
        }
        std::optional<RoadmapState> roadmaps;
        if (trace) {
          if (trace->header.grasps != static_cast<int>(scene.grasps.size()))
            throw InputError("trace: it has " + std::to_string(trace->header.grasps) +
                             " grasps but the scene has " + std::to_string(scene.grasps.size()));
          try {
            roadmaps =
                replay(trace->events, events.value_or(trace->events.size()), trace->header.grasps);
          } catch (const std::invalid_argument& e) {
            throw InputError(std::string("trace: ") + e.what());
          }
          view.roadmaps = &*roadmaps;
          view.turningRadius = trace->header.turning_radius;
        }
        std::shared_ptr<const RobotModel> standing;
        if (motion) {
          view.motion = &motion->motion;
          view.model = motion->model.get();
        } else if (time && view.layers.has(render::Layer::Robot)) {
          try {
            standing = sceneRobot(scene);
            view.model = standing.get();
          } catch (const InputError& e) {
            PyErr_WarnEx(PyExc_UserWarning,
                         (std::string(e.what()) + "; drawing the robot's footprint").c_str(), 1);
          }
        }
        view.scene = &scene;
        view.plan = plan ? &plan->plan : nullptr;
        view.time = time;
        render::Image image;
        render::Status s;
        {
          py::gil_scoped_release release;
          const CollisionWorld world(scene);
          view.world = &world;
          s = render::renderOffscreen(view, image);
        }
        if (!s.ok())
          throw std::runtime_error(
              s.code == render::Status::Code::NoDisplay
                  ? "cannot render headless: " + s.message +
                        "; install the Debian packages libegl1 libegl-mesa0 libgl1-mesa-dri "
                        "libopengl0"
                  : s.message);
        py::array_t<std::uint8_t> out({image.height, image.width, 4});
        std::copy(image.rgba.begin(), image.rgba.end(), out.mutable_data());
        return out;
      },
      py::arg("scene"), py::kw_only(), py::arg("plan") = nullptr, py::arg("trace") = nullptr,
      py::arg("events") = py::none(), py::arg("motion") = nullptr, py::arg("time") = py::none(),
      py::arg("camera") = "top", py::arg("size") = std::tuple<int, int>{1280, 720},
      py::arg("layers") = "default",
      "draw the scene headless (EGL) as `pivot render` does, with a plan, a trace's roadmaps "
      "after its first `events` events, a motion's frame or a plan's playback at `time`; an "
      "RGBA image as a (height, width, 4) uint8 array, row 0 at the top");
}

}  // namespace pivot::python
