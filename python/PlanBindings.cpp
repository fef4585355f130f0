#include <chrono>
#include <cmath>
#include <limits>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "Bindings.h"
#include "PlanHandle.h"
#include "pipeline/PlanningRun.h"
#include "plan/PlanJson.h"
#include "plan/PlanValidator.h"
#include "trace/TraceJson.h"

namespace pivot::python {

namespace {

RegraspSettings settingsFor(const Scene& scene, std::optional<std::uint64_t> seed,
                            const std::string& method, std::optional<double> timeLimit,
                            const std::vector<std::string>& without, bool optimize,
                            std::optional<int> visibilityStop, std::optional<int> visibilityCap) {
  RegraspSettings s = sceneRegraspSettings(scene);
  const auto found = findMethod(method);
  if (!found)
    throw InputError("method: unknown planner '" + method + "'; the planners are " + methodNames());
  s.method = *found;
  for (const std::string& name : without) {
    const auto a = findAddition(name);
    if (!a)
      throw InputError("without: unknown addition '" + name + "'; the additions are " +
                       additionNames());
    s.without.set(static_cast<std::size_t>(*a));
  }
  s.seed = seed.value_or(scene.planner.seed);
  s.time_limit_s = timeLimit.value_or(scene.planner.time_limit_s);
  if (!std::isfinite(s.time_limit_s) || s.time_limit_s <= 0.0 || s.time_limit_s > 86400.0)
    throw InputError("time_limit: expected seconds in (0, 86400], got " +
                     std::to_string(s.time_limit_s));
  s.optimize = optimize;
  for (const auto& [value, what] :
       {std::pair{visibilityStop, "visibility_stop"}, std::pair{visibilityCap, "visibility_cap"}})
    if (value && *value < 1)
      throw InputError(std::string(what) + ": expected at least 1, got " + std::to_string(*value));
  if (visibilityStop) s.visibility_stop = *visibilityStop;
  if (visibilityCap) s.visibility_max_nodes = *visibilityCap;
  return s;
}

// The poses of samples as rows (x, y, yaw); NaN rows where a sample has no edge frame.
Eigen::MatrixXd poses(const std::vector<PlanSample>& samples, int which) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(samples.size()), 3);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const PlanSample& s = samples[i];
    const std::optional<Pose2> p = which == 0 ? s.object : which == 1 ? s.robot : s.edge;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.row(static_cast<Eigen::Index>(i)) << (p ? p->x : nan), (p ? p->y : nan), (p ? p->yaw : nan);
  }
  return out;
}

py::dict segmentDict(const PlanSegment& seg) {
  py::dict d;
  const bool transfer = seg.type == PlanSegment::Type::Transfer;
  d["type"] = transfer ? "transfer" : "transit";
  d["grasp"] = transfer ? py::object(py::int_(seg.grasp)) : py::none();
  d["from_grasp"] = transfer ? py::none() : py::object(py::int_(seg.from_grasp));
  d["to_grasp"] = transfer ? py::none() : py::object(py::int_(seg.to_grasp));
  d["object"] = poses(seg.samples, 0);
  d["robot"] = poses(seg.samples, 1);
  d["edge"] = poses(seg.samples, 2);
  return d;
}

}  // namespace

void bindPlanning(py::module_& m) {
  py::class_<PlanHandle>(m, "Plan", "A pivot-plan/1 plan, and the planner's trace when made here.")
      .def_property_readonly("status",
                             [](const PlanHandle& h) { return statusName(h.plan.status); })
      .def_property_readonly(
          "solved", [](const PlanHandle& h) { return h.plan.status == PlanStatus::Solved; })
      .def_property_readonly(
          "message", [](const PlanHandle& h) { return h.plan.message; }, "why, when not solved")
      .def_property_readonly("scene", [](const PlanHandle& h) { return h.plan.scene; })
      .def_property_readonly("seed", [](const PlanHandle& h) { return h.plan.seed; })
      .def_property_readonly("planning_time_s",
                             [](const PlanHandle& h) { return h.plan.planning_time_s; })
      .def_property_readonly("regrasps", [](const PlanHandle& h) { return h.plan.regrasps(); })
      .def_property_readonly(
          "motion_time_s",
          [](const PlanHandle& h) { return h.plan.stats.value("motion_time_s", 0.0); },
          "the plan's cost: estimated seconds of robot motion")
      .def_property_readonly(
          "stats", [](const PlanHandle& h) { return toPython(h.plan.stats); },
          "the planner's figures (nodes, phase times, optimizer changes)")
      .def_property_readonly(
          "segments",
          [](const PlanHandle& h) {
            py::list out;
            for (const PlanSegment& s : h.plan.segments) out.append(segmentDict(s));
            return out;
          },
          "dicts of type (transfer, transit), grasp or from_grasp and to_grasp, and object, "
          "robot and edge poses as N x 3 arrays (x, y, yaw; edge NaN on transits)")
      .def(
          "samples",
          [](const PlanHandle& h) {
            std::vector<PlanSample> all;
            Eigen::VectorXi segment;
            std::size_t n = 0;
            for (const PlanSegment& s : h.plan.segments) n += s.samples.size();
            segment.resize(static_cast<Eigen::Index>(n));
            for (std::size_t i = 0; i < h.plan.segments.size(); ++i)
              for (const PlanSample& s : h.plan.segments[i].samples) {
                segment[static_cast<Eigen::Index>(all.size())] = static_cast<int>(i);
                all.push_back(s);
              }
            py::dict d;
            d["segment"] = segment;
            d["object"] = poses(all, 0);
            d["robot"] = poses(all, 1);
            d["edge"] = poses(all, 2);
            return d;
          },
          "every sample of the plan: segment index (N), object, robot and edge poses (N x 3)")
      .def_property_readonly(
          "trace",
          [](const PlanHandle& h) -> py::object {
            if (!h.trace) return py::none();
            return py::cast(h.trace);
          },
          "the planner's trace (pivot.Trace), or None for a plan read from a file")
      .def(
          "save", [](const PlanHandle& h, const std::filesystem::path& f) { savePlan(h.plan, f); },
          py::arg("file"))
      .def("to_json", [](const PlanHandle& h) { return planToText(h.plan); })
      .def("__repr__", [](const PlanHandle& h) {
        return "<pivot.Plan " + std::string(statusName(h.plan.status)) + ", " +
               std::to_string(h.plan.regrasps()) + " regrasps>";
      });

  m.def(
      "plan",
      [](const Scene& scene, std::optional<std::uint64_t> seed, const std::string& method,
         std::optional<double> timeLimit, const std::vector<std::string>& without, bool optimize,
         bool trace, std::optional<int> visibilityStop, std::optional<int> visibilityCap) {
        const auto started = std::chrono::steady_clock::now();
        RegraspSettings settings = settingsFor(scene, seed, method, timeLimit, without, optimize,
                                               visibilityStop, visibilityCap);
        settings.clock_start = started;
        PlanHandle out;
        {
          py::gil_scoped_release release;
          checkedWorld(scene);  // refuses what `pivot plan` refuses, with its lines
          RegraspPlanner planner(scene, settings);
          PlanningRun run = runPlanning(planner, scene, settings);
          out.plan = std::move(run.plan);
          if (trace) {
            auto file = std::make_shared<TraceFile>();
            file->header = {scene.name, settings.seed, static_cast<int>(scene.grasps.size()),
                            scene.planner.turning_radius};
            file->events = planner.trace().events();
            out.trace = std::move(file);
          }
        }
        return out;
      },
      py::arg("scene"), py::kw_only(), py::arg("seed") = py::none(), py::arg("method") = "full",
      py::arg("time_limit") = py::none(), py::arg("without") = std::vector<std::string>{},
      py::arg("optimize") = true, py::arg("trace") = true, py::arg("visibility_stop") = py::none(),
      py::arg("visibility_cap") = py::none(),
      "plan as `pivot plan` does (the scene's seed and time limit unless given; method and "
      "additions by name, pivot.methods() lists them); the GIL is released while it runs. A plan "
      "that fails the validator is never solved.");

  m.def(
      "methods",
      [] {
        py::dict methods, additions;
        for (const MethodInfo& mi : plannerMethods()) methods[mi.name] = mi.description;
        for (const AdditionInfo& a : plannerAdditions()) additions[a.name] = a.description;
        py::dict d;
        d["methods"] = methods;
        d["additions"] = additions;
        return d;
      },
      "the planner methods and the full method's additions, with what each does");

  m.def(
      "load_plan",
      [](const std::filesystem::path& file) {
        PlanHandle h;
        h.plan = loadPlan(file);
        return h;
      },
      py::arg("file"));

  m.def(
      "validate",
      [](const Scene& scene, const PlanHandle& plan) {
        PlanReport report;
        {
          py::gil_scoped_release release;
          const CollisionWorld world(scene);
          report = validatePlan(scene, world, plan.plan);
        }
        py::dict d;
        d["valid"] = report.valid();
        d["message"] = report.violation ? report.violation->describe() : std::string();
        d["summary"] = report.summary();
        d["transfers"] = report.transfers;
        d["transits"] = report.transits;
        d["samples"] = report.samples;
        d["object_path_m"] = report.object_path_m;
        d["walk_m"] = report.walk_m;
        return d;
      },
      py::arg("scene"), py::arg("plan"),
      "check a plan against a scene as `pivot validate` does: valid, message (the first "
      "violation), summary and the figures");
}

}  // namespace pivot::python
