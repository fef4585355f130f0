#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "Bindings.h"
#include "MotionHandle.h"
#include "PlanHandle.h"
#include "motion/MotionGenerator.h"
#include "motion/MotionJson.h"
#include "plan/PlanValidator.h"
#include "scene/SceneJson.h"

namespace pivot::python {

namespace {

/// A plan that cannot be made into a motion: not valid, or the generator or its checks refuse.
struct MotionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Eigen::MatrixXd poseRows(const std::vector<MotionFrame>& frames, bool base) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(frames.size()), 7);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Eigen::Isometry3d& p = base ? frames[i].base : frames[i].object;
    const Eigen::Quaterniond q(p.linear());
    out.row(static_cast<Eigen::Index>(i)) << p.translation().x(), p.translation().y(),
        p.translation().z(), q.w(), q.x(), q.y(), q.z();
  }
  return out;
}

Eigen::MatrixXd pose2Rows(const std::vector<Pose2>& poses) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(poses.size()), 3);
  for (std::size_t i = 0; i < poses.size(); ++i)
    out.row(static_cast<Eigen::Index>(i)) << poses[i].x, poses[i].y, poses[i].yaw;
  return out;
}

// The motion's robot: beside the motion file and the folders above it, beside the scene if
// one is given, then in the project.
std::shared_ptr<const RobotModel> motionRobot(const Motion& motion,
                                              const std::filesystem::path& file,
                                              const Scene* scene) {
  return std::make_shared<const RobotModel>(loadMotionRobot(
      motion, file.string(),
      "beside the motion, in the folders above it, beside the scene and in the project",
      [&](const std::string& name) {
        auto path = findBeside(file, name);
        if (!path && scene) path = resolveScenePath(*scene, name);
        for (const std::filesystem::path& dir : projectDirs()) {
          std::error_code ec;
          if (!path && std::filesystem::is_regular_file(dir / name, ec)) path = dir / name;
        }
        return path;
      }));
}

}  // namespace

const MotionContacts& MotionHandle::contacts() const {
  if (!contacts_) contacts_ = motionContacts(*model, motion);
  return *contacts_;
}

void bindMotion(py::module_& m) {
  py::register_exception<MotionError>(m, "MotionError", PyExc_RuntimeError);

  py::class_<MotionHandle>(m, "Motion",
                           "A pivot-motion/1 whole-body motion: the robot and the box every dt.")
      .def_property_readonly("dt", [](const MotionHandle& h) { return h.motion.dt; })
      .def_property_readonly("duration",
                             [](const MotionHandle& h) {
                               return h.motion.frames.empty() ? 0.0 : h.motion.frames.back().t;
                             })
      .def_property_readonly("robot", [](const MotionHandle& h) { return h.motion.robot; })
      .def_property_readonly("joint_names",
                             [](const MotionHandle& h) { return h.motion.joint_names; })
      .def_property_readonly(
          "t",
          [](const MotionHandle& h) {
            Eigen::VectorXd t(static_cast<Eigen::Index>(h.motion.frames.size()));
            for (std::size_t i = 0; i < h.motion.frames.size(); ++i)
              t[static_cast<Eigen::Index>(i)] = h.motion.frames[i].t;
            return t;
          },
          "frame times, s (N)")
      .def_property_readonly(
          "q",
          [](const MotionHandle& h) {
            const auto& f = h.motion.frames;
            Eigen::MatrixXd q(static_cast<Eigen::Index>(f.size()),
                              static_cast<Eigen::Index>(h.motion.joint_names.size()));
            for (std::size_t i = 0; i < f.size(); ++i)
              q.row(static_cast<Eigen::Index>(i)) = f[i].q.transpose();
            return q;
          },
          "joint positions, rad (N x joints, in joint_names' order)")
      .def(
          "joint",
          [](const MotionHandle& h, const std::string& name) {
            const auto& names = h.motion.joint_names;
            const auto it = std::find(names.begin(), names.end(), name);
            if (it == names.end()) throw InputError("the motion has no joint '" + name + "'");
            const Eigen::Index j = it - names.begin();
            Eigen::VectorXd v(static_cast<Eigen::Index>(h.motion.frames.size()));
            for (std::size_t i = 0; i < h.motion.frames.size(); ++i)
              v[static_cast<Eigen::Index>(i)] = h.motion.frames[i].q[j];
            return v;
          },
          py::arg("name"), "one joint's positions over time, rad (N)")
      .def_property_readonly(
          "joint_limits",
          [](const MotionHandle& h) {
            return py::make_tuple(h.model->lowerLimits(), h.model->upperLimits());
          },
          "(lower, upper) limits of the joints, rad, from the robot model")
      .def_property_readonly(
          "base", [](const MotionHandle& h) { return poseRows(h.motion.frames, true); },
          "the root link's pose: x, y, z, qw, qx, qy, qz (N x 7)")
      .def_property_readonly(
          "box", [](const MotionHandle& h) { return poseRows(h.motion.frames, false); },
          "the box's centre pose, tilt included (N x 7)")
      .def_property_readonly(
          "com",
          [](const MotionHandle& h) {
            Eigen::MatrixXd c(static_cast<Eigen::Index>(h.motion.frames.size()), 3);
            for (std::size_t i = 0; i < h.motion.frames.size(); ++i)
              c.row(static_cast<Eigen::Index>(i)) = h.motion.frames[i].com.transpose();
            return c;
          },
          "centre of mass, m (N x 3)")
      .def_property_readonly(
          "zmp",
          [](const MotionHandle& h) {
            Eigen::MatrixXd z(static_cast<Eigen::Index>(h.motion.frames.size()), 2);
            for (std::size_t i = 0; i < h.motion.frames.size(); ++i)
              z.row(static_cast<Eigen::Index>(i)) = h.motion.frames[i].zmp.transpose();
            return z;
          },
          "the cart-table ZMP, m (N x 2)")
      .def_property_readonly(
          "support",
          [](const MotionHandle& h) {
            std::vector<std::string> s;
            for (const MotionFrame& f : h.motion.frames) s.push_back(supportName(f.support));
            return s;
          },
          "double, left or right per frame")
      .def_property_readonly(
          "phase",
          [](const MotionHandle& h) {
            std::vector<std::string> s;
            for (const MotionFrame& f : h.motion.frames) s.push_back(motionPhaseName(f.phase));
            return s;
          },
          "pivot, step, release, walk or grasp per frame")
      .def_property_readonly(
          "grasp",
          [](const MotionHandle& h) {
            std::vector<bool> g;
            for (const MotionFrame& f : h.motion.frames) g.push_back(f.grasp);
            return g;
          },
          "whether both hands hold the box, per frame")
      .def_property_readonly(
          "events",
          [](const MotionHandle& h) {
            py::list out;
            for (const MotionEvent& e : h.motion.events)
              out.append(py::dict(py::arg("t") = e.t, py::arg("type") = motionEventName(e.type),
                                  py::arg("detail") = e.detail));
            return out;
          })
      .def_property_readonly(
          "summary",
          [](const MotionHandle& h) {
            const MotionSummary& s = h.motion.summary;
            return py::dict(
                py::arg("duration_s") = s.duration_s, py::arg("pivots") = s.pivots,
                py::arg("steps") = s.steps, py::arg("max_hand_error_m") = s.max_hand_error_m,
                py::arg("min_zmp_margin_m") = s.min_zmp_margin_m,
                py::arg("joint_limit_violations") = s.joint_limit_violations,
                py::arg("link_obstacle_contact_frames") = s.link_obstacle_contact_frames,
                py::arg("link_box_contact_frames") = s.link_box_contact_frames,
                py::arg("self_contact_frames") = s.self_contact_frames,
                py::arg("generation_time_s") = s.generation_time_s);
          })
      .def_property_readonly(
          "footsteps",
          [](const MotionHandle& h) {
            const auto& steps = h.contacts().footsteps;
            std::vector<std::string> foot;
            Eigen::VectorXd lift(static_cast<Eigen::Index>(steps.size())), land(lift.size());
            std::vector<Pose2> from, to;
            for (std::size_t i = 0; i < steps.size(); ++i) {
              foot.push_back(footName(steps[i].foot));
              lift[static_cast<Eigen::Index>(i)] = steps[i].lift_s;
              land[static_cast<Eigen::Index>(i)] = steps[i].land_s;
              from.push_back(steps[i].from);
              to.push_back(steps[i].to);
            }
            return py::dict(py::arg("foot") = foot, py::arg("lift_t") = lift,
                            py::arg("land_t") = land, py::arg("from") = pose2Rows(from),
                            py::arg("to") = pose2Rows(to));
          },
          "the steps as the frames show them: foot, lift_t, land_t (S), from and to sole poses "
          "(S x 3)")
      .def_property_readonly(
          "soles",
          [](const MotionHandle& h) {
            std::vector<Pose2> left, right;
            for (const Stance& s : h.contacts().soles) {
              left.push_back(s.left);
              right.push_back(s.right);
            }
            return py::dict(py::arg("left") = pose2Rows(left), py::arg("right") = pose2Rows(right));
          },
          "each sole's pose on the floor per frame (N x 3)")
      .def_property_readonly(
          "zmp_margin",
          [](const MotionHandle& h) {
            const auto& m = h.contacts().zmp_margins;
            return Eigen::VectorXd(
                Eigen::Map<const Eigen::VectorXd>(m.data(), static_cast<Eigen::Index>(m.size())));
          },
          "distance of the ZMP inside the support polygon per frame, m (< 0 outside)")
      .def(
          "support_polygon",
          [](const MotionHandle& h, std::size_t frame) {
            const auto& polygons = h.contacts().polygons;
            if (frame >= polygons.size())
              throw py::index_error("frame " + std::to_string(frame) + ": the motion has " +
                                    std::to_string(polygons.size()) + " frames");
            const auto& p = polygons[frame];
            Eigen::MatrixXd out(static_cast<Eigen::Index>(p.size()), 2);
            for (std::size_t v = 0; v < p.size(); ++v)
              out.row(static_cast<Eigen::Index>(v)) = p[v].transpose();
            return out;
          },
          py::arg("frame"),
          "the convex hull of the soles in support at a frame, counter-clockwise (K x 2)")
      .def(
          "save",
          [](const MotionHandle& h, const std::filesystem::path& f) { saveMotion(h.motion, f); },
          py::arg("file"));

  m.def(
      "make_motion",
      [](const Scene& scene, const PlanHandle& plan, double dt, bool allowContacts) {
        if (!(dt >= 0.001 && dt <= 0.1))
          throw InputError("dt: expected seconds in [0.001, 0.1], got " + std::to_string(dt));
        MotionHandle out;
        out.model = sceneRobot(scene);
        {
          py::gil_scoped_release release;
          const CollisionWorld world = checkedWorld(scene);
          if (const PlanReport r = validatePlan(scene, world, plan.plan); !r.valid())
            throw MotionError("cannot be executed: not valid: " + r.violation->describe());
          MotionSettings settings = sceneMotionSettings(scene);
          settings.dt = dt;
          settings.checks.link_contacts_fail = !allowContacts;
          MotionResult result = generateMotion(scene, plan.plan, *out.model, world, settings);
          if (!result.ok) throw MotionError("cannot be executed: " + result.message);
          out.motion = std::move(result.motion);
        }
        return out;
      },
      py::arg("scene"), py::arg("plan"), py::kw_only(), py::arg("dt") = 0.01,
      py::arg("allow_contacts") = false,
      "HRP-2's whole-body motion for a plan, as `pivot motion` makes it (pivot.MotionError when "
      "the plan is not valid or cannot be executed); the GIL is released while it runs");

  m.def(
      "load_motion",
      [](const std::filesystem::path& file, const Scene* scene) {
        MotionHandle h;
        h.motion = loadMotion(file);
        h.model = motionRobot(h.motion, file, scene);
        if (h.model->jointNames() != h.motion.joint_names)
          throw InputError(file.string() +
                           ": the robot model's joints are not the motion's "
                           "joint_names");
        return h;
      },
      py::arg("file"), py::arg("scene") = nullptr,
      "read a pivot-motion/1 file and its robot model (found beside it, beside the scene if "
      "given, or in the project)");
}

}  // namespace pivot::python
