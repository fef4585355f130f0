#include "RobotGeometry.h"

#include "Palette.h"

#include "robot/Kinematics.h"
#include "robot/Standing.h"

namespace pivot::render {

RobotGeometry::RobotGeometry(const RobotModel& model) : model_(&model) {
  for (const RobotLink& link : model.links()) {
    std::vector<TriangleMesh> meshes;
    for (const RobotVisual& v : link.visuals)
      meshes.push_back(v.shape == RobotVisual::Shape::Mesh ? loadTriangleMesh(v.mesh)
                                                           : TriangleMesh{});
    meshes_.push_back(std::move(meshes));
  }
}

void RobotGeometry::build(const Eigen::Isometry3d& base, const Eigen::VectorXd& q,
                          DrawList& out) const {
  build(forwardKinematics(*model_, base, q), out);
}

void RobotGeometry::build(const Motion& motion, const MotionFrame& frame, DrawList& out,
                          const std::vector<bool>* contacts) const {
  const Eigen::VectorXd q =
      configurationByName(*model_, motion.joint_names, frame.q, standingConfiguration(*model_));
  build(forwardKinematics(*model_, frame.base, q), out, contacts);
}

void RobotGeometry::build(const std::vector<Eigen::Isometry3d>& linkPoses, DrawList& out,
                          const std::vector<bool>* contacts) const {
  const auto& links = model_->links();
  for (std::size_t l = 0; l < links.size() && l < linkPoses.size(); ++l) {
    for (std::size_t k = 0; k < links[l].visuals.size(); ++k) {
      const RobotVisual& v = links[l].visuals[k];
      const Eigen::Isometry3d pose = linkPoses[l] * v.origin;
      const bool touching = contacts != nullptr && l < contacts->size() && (*contacts)[l];
      const Rgba c =
          touching ? palette::kContact : Rgba{v.rgba[0], v.rgba[1], v.rgba[2], v.rgba[3]};
      switch (v.shape) {
        case RobotVisual::Shape::Box:
          out.box(pose, v.size, c);
          break;
        case RobotVisual::Shape::Cylinder:
          out.cylinder(pose, v.size.x(), v.size.y(), c);
          break;
        case RobotVisual::Shape::Sphere:
          out.sphere(pose, v.size.x(), c);
          break;
        case RobotVisual::Shape::Mesh: {
          const TriangleMesh& mesh = meshes_[l][k];
          auto vertex = [&](int i) {
            const auto& p = mesh.vertices[static_cast<std::size_t>(i)];
            return pose *
                   Eigen::Vector3d(p[0] * v.scale.x(), p[1] * v.scale.y(), p[2] * v.scale.z());
          };
          for (const auto& t : mesh.triangles)
            out.litTriangle(vertex(t[0]), vertex(t[1]), vertex(t[2]), c);
          break;
        }
      }
    }
  }
}

}  // namespace pivot::render

namespace pivot::render {

void buildSimulatedBody(const RobotGeometry& robot, const Scene& scene, const Motion& motion,
                        const MotionFrame& frame, DrawList& out) {
  robot.build(motion, frame, out);
  for (Vertex& v : out.triangles) {
    v.r = palette::kSimulated.r;
    v.g = palette::kSimulated.g;
    v.b = palette::kSimulated.b;
    v.a = palette::kSimulated.a;
  }
  const Eigen::Vector3d half(scene.object_sx / 2, scene.object_sy / 2, scene.object_sz / 2);
  Rgba edge = palette::kSimulated;
  edge.a = 1.0f;
  for (int i = 0; i < 8; ++i)
    for (int axis = 0; axis < 3; ++axis) {
      const int j = i | (1 << axis);
      if (j == i) continue;
      auto corner = [&](int k) {
        return frame.object * Eigen::Vector3d(k & 1 ? half.x() : -half.x(),
                                              k & 2 ? half.y() : -half.y(),
                                              k & 4 ? half.z() : -half.z());
      };
      out.line(corner(i), corner(j), edge);
    }
  out.marker(frame.zmp.x(), frame.zmp.y(), 0.01, MarkerShape::Diamond, 10.0, edge);
}

}  // namespace pivot::render
