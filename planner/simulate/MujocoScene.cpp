#include "simulate/MujocoScene.h"

#include <charconv>
#include <cmath>
#include <variant>

#include <Eigen/Geometry>

#include "collision/MeshLoader.h"
#include "error/InputError.h"
#include "scene/XmlText.h"

namespace pivot {

namespace {

/// Shortest text that reads back as the same double.
std::string num(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

/// pos and quat attributes of a pose.
std::string placement(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  return "pos=\"" + vec(pose.translation()) + "\" quat=\"" + num(q.w()) + " " + num(q.x()) + " " +
         num(q.y()) + " " + num(q.z()) + "\"";
}

// Collision classes (contype / conaffinity): a pair collides when either's contype meets the
// other's conaffinity. The world (1/6) meets the robot (2/1) and the box (4/1); robot and box
// do not meet each other, nor themselves.
constexpr const char* kWorldBits = "contype=\"1\" conaffinity=\"6\"";
constexpr const char* kRobotBits = "contype=\"2\" conaffinity=\"1\"";
constexpr const char* kBoxBits = "contype=\"4\" conaffinity=\"1\"";

struct Writer {
  const RobotModel& model;
  const PhysicsSettings& settings;
  std::string assets;
  std::string actuators;
  int meshes = 0;

  std::string geom(const RobotVisual& shape, const std::string& link) {
    // Sliding and torsional friction (condim 4): a sole is a patch, not a point.
    const std::string common = placement(shape.origin) + " " + kRobotBits +
                               " condim=\"4\" friction=\"" + num(settings.foot_friction) + " " +
                               num(settings.foot_torsional_friction) + " 0.0001\"";
    switch (shape.shape) {
      case RobotVisual::Shape::Box:
        return "<geom type=\"box\" size=\"" + vec(shape.size / 2) + "\" " + common + "/>";
      case RobotVisual::Shape::Cylinder:
        return "<geom type=\"cylinder\" size=\"" + num(shape.size.x()) + " " +
               num(shape.size.y() / 2) + "\" " + common + "/>";
      case RobotVisual::Shape::Sphere:
        return "<geom type=\"sphere\" size=\"" + num(shape.size.x()) + "\" " + common + "/>";
      case RobotVisual::Shape::Mesh: {
        // Inline vertices (MuJoCo collides with their convex hull), so any format assimp reads
        // works.
        const TriangleMesh mesh = loadTriangleMesh(shape.mesh);
        const std::string name = "mesh" + std::to_string(meshes++) + "_" + link;
        assets += "<mesh name=\"" + xmlText(name) + "\" vertex=\"";
        for (const auto& v : mesh.vertices)
          assets += num(v[0] * shape.scale.x()) + " " + num(v[1] * shape.scale.y()) + " " +
                    num(v[2] * shape.scale.z()) + " ";
        assets += "\"/>\n";
        return "<geom type=\"mesh\" mesh=\"" + xmlText(name) + "\" " + common + "/>";
      }
    }
    return {};
  }

  void body(int linkIndex, int depth, std::string& out) {
    const RobotLink& link = model.links()[linkIndex];
    const std::string indent(2 * depth, ' ');
    if (link.parentJoint < 0) {
      out += indent + "<body name=\"" + xmlText(link.name) + "\">\n";
      out += indent + "  <freejoint name=\"root\"/>\n";
    } else {
      const RobotJoint& joint = model.joints()[link.parentJoint];
      out +=
          indent + "<body name=\"" + xmlText(link.name) + "\" " + placement(joint.origin) + ">\n";
      if (joint.type != RobotJoint::Type::Fixed) {
        const bool slide = joint.type == RobotJoint::Type::Prismatic;
        out += indent + "  <joint name=\"" + xmlText(joint.name) + "\" type=\"" +
               (slide ? "slide" : "hinge") + "\" axis=\"" + vec(joint.axis) + "\" armature=\"" +
               num(settings.armature) + "\"";
        if (std::isfinite(joint.lower) && std::isfinite(joint.upper) && joint.lower < joint.upper)
          out += " limited=\"true\" range=\"" + num(joint.lower) + " " + num(joint.upper) + "\"";
        out += "/>\n";
        actuators +=
            "<motor name=\"" + xmlText(joint.name) + "\" joint=\"" + xmlText(joint.name) + "\"";
        if (joint.effort > 0)
          actuators += " ctrllimited=\"true\" ctrlrange=\"" + num(-joint.effort) + " " +
                       num(joint.effort) + "\"";
        actuators += "/>\n";
      }
    }
    if (link.mass > 0) {
      const Eigen::Matrix3d& I = link.inertia;
      out += indent + "  <inertial pos=\"" + vec(link.com) + "\" mass=\"" + num(link.mass) +
             "\" fullinertia=\"" + num(I(0, 0)) + " " + num(I(1, 1)) + " " + num(I(2, 2)) + " " +
             num(I(0, 1)) + " " + num(I(0, 2)) + " " + num(I(1, 2)) + "\"/>\n";
    }
    for (const RobotVisual& shape : link.collisions)
      out += indent + "  " + geom(shape, link.name) + "\n";
    for (const RobotJoint& joint : model.joints())
      if (joint.parentLink == linkIndex) body(joint.childLink, depth + 1, out);
    out += indent + "</body>\n";
  }
};

/// The pieces of a mesh that share no vertex, each its vertices' indices.
std::vector<std::vector<int>> connectedPieces(const TriangleMesh& mesh) {
  std::vector<int> parent(mesh.vertices.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto root = [&](int v) {
    while (parent[static_cast<std::size_t>(v)] != v)
      v = parent[static_cast<std::size_t>(v)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
    return v;
  };
  for (const auto& t : mesh.triangles)
    for (int k = 1; k < 3; ++k) parent[static_cast<std::size_t>(root(t[k]))] = root(t[0]);
  std::vector<std::vector<int>> pieces;
  std::vector<int> pieceOf(parent.size(), -1);
  std::vector<bool> used(parent.size(), false);
  for (const auto& t : mesh.triangles)
    for (int v : t) used[static_cast<std::size_t>(v)] = true;
  for (std::size_t v = 0; v < parent.size(); ++v) {
    if (!used[v]) continue;
    int& piece = pieceOf[static_cast<std::size_t>(root(static_cast<int>(v)))];
    if (piece < 0) {
      piece = static_cast<int>(pieces.size());
      pieces.emplace_back();
    }
    pieces[static_cast<std::size_t>(piece)].push_back(static_cast<int>(v));
  }
  return pieces;
}

/// Whether a closed piece is convex: every vertex on one side of each of its triangles' planes.
/// MuJoCo collides a mesh as its convex hull, which is the piece itself only then.
bool convex(const TriangleMesh& mesh, const std::vector<int>& piece) {
  std::vector<bool> in(mesh.vertices.size(), false);
  for (int v : piece) in[static_cast<std::size_t>(v)] = true;
  auto at = [&](int v) {
    const auto& p = mesh.vertices[static_cast<std::size_t>(v)];
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  Eigen::AlignedBox3d bounds;
  for (int v : piece) bounds.extend(at(v));
  const double tolerance = 1e-6 * bounds.diagonal().norm();
  for (const auto& t : mesh.triangles) {
    if (!in[static_cast<std::size_t>(t[0])]) continue;
    const Eigen::Vector3d a = at(t[0]);
    const Eigen::Vector3d n = (at(t[1]) - a).cross(at(t[2]) - a);
    if (n.norm() < 1e-12) continue;
    const Eigen::Vector3d unit = n.normalized();
    bool above = false, below = false;
    for (int v : piece) {
      const double side = unit.dot(at(v) - a);
      above = above || side > tolerance;
      below = below || side < -tolerance;
    }
    if (above && below) return false;
  }
  return true;
}

}  // namespace

std::vector<ServoGains> servoGains(const RobotModel& model, const MotionLinks& links,
                                   const PhysicsSettings& settings) {
  std::vector<ServoGains> gains(static_cast<std::size_t>(model.dof()), {settings.kp, settings.kd});
  for (const std::string& name : {links.left_sole, links.right_sole}) {
    int link = model.linkIndex(name);
    if (link < 0) throw InputError("the robot model has no sole link '" + name + "'");
    while (link > 0) {
      const RobotJoint& joint = model.joints()[model.links()[link].parentJoint];
      if (joint.qIndex >= 0)
        gains[static_cast<std::size_t>(joint.qIndex)] = {settings.leg_kp, settings.leg_kd};
      link = joint.parentLink;
    }
  }
  return gains;
}

MujocoScene buildMujocoScene(const RobotModel& model, const Scene& scene,
                             const PhysicsSettings& settings) {
  MujocoScene result;
  Writer writer{model, settings, {}, {}};
  std::string robot;
  writer.body(0, 2, robot);

  std::string world;
  world += "    <geom name=\"" + std::string(kMujocoFloor) +
           "\" type=\"plane\" size=\"0 0 1\" solref=\"0.005 1\" " + kWorldBits + " friction=\"" +
           num(settings.box_friction) + " 0.005 0.0001\"/>\n";
  int index = 0;
  for (const Obstacle& obstacle : scene.obstacles) {
    ++index;
    const std::string name =
        obstacle.name.empty() ? "obstacle" + std::to_string(index) : obstacle.name;
    if (const auto* box = std::get_if<BoxObstacle>(&obstacle.shape)) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = Eigen::Vector3d(box->cx, box->cy, box->height / 2);
      pose.linear() = Eigen::AngleAxisd(box->yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      world += "    <geom name=\"obstacle:" + xmlText(name) + "\" type=\"box\" size=\"" +
               vec(Eigen::Vector3d(box->sx, box->sy, box->height) / 2) + "\" " + placement(pose) +
               " " + kWorldBits + " friction=\"" + num(settings.box_friction) +
               " 0.005 0.0001\"/>\n";
    } else {
      // Each piece of the mesh that shares no vertex with another is a static mesh geom, in
      // the scene's placement: MuJoCo collides it as its convex hull, so a piece that is not
      // convex is left out rather than filled in.
      const auto& placed = std::get<MeshObstacle>(obstacle.shape);
      const TriangleMesh mesh = loadTriangleMesh(placed.resolved);
      const double c = std::cos(placed.pose.yaw), sn = std::sin(placed.pose.yaw);
      const std::vector<std::vector<int>> pieces = connectedPieces(mesh);
      for (std::size_t k = 0; k < pieces.size(); ++k) {
        const std::string piece =
            name + (pieces.size() > 1 ? " piece " + std::to_string(k + 1) : "");
        if (pieces[k].size() < 4 || !convex(mesh, pieces[k])) {
          result.left_out.push_back(piece +
                                    ": not convex, so not simulated (MuJoCo collides a "
                                    "mesh as its convex hull)");
          continue;
        }
        const std::string asset = "obstacle" + std::to_string(index) + "_" + std::to_string(k);
        writer.assets += "<mesh name=\"" + asset + "\" vertex=\"";
        for (int v : pieces[k]) {
          const auto& p = mesh.vertices[static_cast<std::size_t>(v)];
          const double x = p[0] * placed.scale, y = p[1] * placed.scale;
          writer.assets += num(placed.pose.x + c * x - sn * y) + " " +
                           num(placed.pose.y + sn * x + c * y) + " " + num(p[2] * placed.scale) +
                           " ";
        }
        writer.assets += "\"/>\n";
        world += "    <geom name=\"obstacle:" + xmlText(name) + ":" + std::to_string(k) +
                 "\" type=\"mesh\" mesh=\"" + asset + "\" " + kWorldBits + " friction=\"" +
                 num(settings.box_friction) + " 0.005 0.0001\"/>\n";
      }
    }
  }
  const Eigen::Vector3d half(scene.object_sx / 2, scene.object_sy / 2, scene.object_sz / 2);
  const double m = settings.box_mass_kg;
  const Eigen::Vector3d inertia(m / 3 * (half.y() * half.y() + half.z() * half.z()),
                                m / 3 * (half.x() * half.x() + half.z() * half.z()),
                                m / 3 * (half.x() * half.x() + half.y() * half.y()));
  std::string box;
  box += "    <body name=\"" + std::string(kMujocoBox) + "\">\n";
  box += "      <freejoint name=\"box_root\"/>\n";
  box += "      <inertial pos=\"0 0 0\" mass=\"" + num(m) + "\" diaginertia=\"" + vec(inertia) +
         "\"/>\n";
  box += "      <geom type=\"box\" size=\"" + vec(half) + "\" " + kBoxBits + " friction=\"" +
         num(settings.box_friction) + " 0.005 0.0001\"/>\n";
  box += "    </body>\n";

  std::string& x = result.mjcf;
  x += "<mujoco model=\"pivot\">\n";
  // Lengths and angles as the URDF writes them: radians, inertias given in full.
  x += "  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\"/>\n";
  x += "  <option timestep=\"" + num(settings.timestep_s) +
       "\" cone=\"elliptic\" impratio=\"10\" noslip_iterations=\"10\"/>\n";
  x += "  <size njmax=\"2000\" nconmax=\"500\"/>\n";
  if (!writer.assets.empty()) x += "  <asset>\n" + writer.assets + "  </asset>\n";
  x += "  <worldbody>\n" + world + robot + box + "  </worldbody>\n";
  x += "  <actuator>\n" + writer.actuators + "  </actuator>\n";
  x += "</mujoco>\n";
  return result;
}

}  // namespace pivot
