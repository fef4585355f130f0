#include "robot/RobotModel.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "error/InputError.h"

namespace pivot {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw InputError(source + ": " + what);
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

Eigen::Vector3d toVector(const urdf::Vector3& v) {
  return {v.x, v.y, v.z};
}

/// Builds our model from urdfdom's, depth first from the root.
class ModelBuilder {
 public:
  ModelBuilder(const urdf::ModelInterface& urdf, const std::filesystem::path& folder,
               const std::string& source, std::unordered_map<std::string, int> jointOrder)
      : urdf_(urdf), folder_(folder), source_(source), jointOrder_(std::move(jointOrder)) {}

  void addSubtree(const urdf::Link& link, int parentJoint, std::vector<RobotLink>& links,
                  std::vector<RobotJoint>& joints) {
    const int linkIndex = static_cast<int>(links.size());
    links.push_back(convertLink(link));
    links.back().parentJoint = parentJoint;

    // urdfdom keeps joints in a map (sorted by name); the file's order is what people expect.
    std::vector<urdf::JointSharedPtr> children = link.child_joints;
    std::stable_sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
      return fileOrder(a->name) < fileOrder(b->name);
    });
    for (const urdf::JointSharedPtr& child : children) {
      const int jointIndex = static_cast<int>(joints.size());
      joints.push_back(convertJoint(*child));
      joints.back().parentLink = linkIndex;
      joints.back().childLink = static_cast<int>(links.size());
      const urdf::LinkConstSharedPtr childLink = urdf_.getLink(child->child_link_name);
      if (!childLink) fail(source_, "joint '" + child->name + "': no child link");
      addSubtree(*childLink, jointIndex, links, joints);
    }
  }

 private:
  int fileOrder(const std::string& jointName) const {
    const auto it = jointOrder_.find(jointName);
    return it == jointOrder_.end() ? std::numeric_limits<int>::max() : it->second;
  }

  RobotLink convertLink(const urdf::Link& link) const {
    RobotLink out;
    out.name = link.name;
    if (link.inertial) {
      const urdf::Inertial& in = *link.inertial;
      if (!(in.mass >= 0.0) || !std::isfinite(in.mass))
        fail(source_, "link '" + link.name + "': mass must be >= 0");
      const Eigen::Isometry3d frame = toIsometry(in.origin);
      Eigen::Matrix3d inertia;
      inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      out.mass = in.mass;
      out.com = frame.translation();
      // URDF gives the tensor in the inertial frame, which may be rotated from the link's.
      out.inertia = frame.linear() * inertia * frame.linear().transpose();
    }
    for (const urdf::VisualSharedPtr& visual : link.visual_array) {
      RobotVisual shape = convertShape(link.name, visual->geometry.get(), visual->origin);
      shape.rgba = colorOf(link.name, *visual);
      out.visuals.push_back(std::move(shape));
    }
    for (const urdf::CollisionSharedPtr& collision : link.collision_array)
      out.collisions.push_back(
          convertShape(link.name, collision->geometry.get(), collision->origin));
    return out;
  }

  RobotVisual convertShape(const std::string& linkName, const urdf::Geometry* geometry,
                           const urdf::Pose& origin) const {
    if (!geometry) fail(source_, "link '" + linkName + "': a shape without geometry");
    RobotVisual shape;
    shape.origin = toIsometry(origin);
    switch (geometry->type) {
      case urdf::Geometry::BOX: {
        shape.shape = RobotVisual::Shape::Box;
        shape.size = toVector(static_cast<const urdf::Box*>(geometry)->dim);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto* cylinder = static_cast<const urdf::Cylinder*>(geometry);
        shape.shape = RobotVisual::Shape::Cylinder;
        shape.size = Eigen::Vector3d(cylinder->radius, cylinder->length, 0.0);
        break;
      }
      case urdf::Geometry::SPHERE: {
        shape.shape = RobotVisual::Shape::Sphere;
        shape.size = Eigen::Vector3d(static_cast<const urdf::Sphere*>(geometry)->radius, 0, 0);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto* mesh = static_cast<const urdf::Mesh*>(geometry);
        shape.shape = RobotVisual::Shape::Mesh;
        shape.mesh = resolveMesh(linkName, mesh->filename);
        shape.scale = toVector(mesh->scale);
        break;
      }
    }
    return shape;
  }

  std::filesystem::path resolveMesh(const std::string& linkName, const std::string& name) const {
    const std::string where = "link '" + linkName + "': mesh '" + name + "'";
    if (name.rfind("package://", 0) == 0)
      fail(source_,
           where + ": package:// names are not supported, give a path relative to the URDF");
    std::filesystem::path path = name.rfind("file://", 0) == 0 ? name.substr(7) : name;
    if (path.is_relative()) path = folder_ / path;
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error))
      fail(source_, where + ": no such file (" + path.string() + ")");
    return path;
  }

  std::array<float, 4> colorOf(const std::string& linkName, const urdf::Visual& visual) const {
    urdf::MaterialSharedPtr material = visual.material;
    // urdfdom resolves named materials only for a link's first visual.
    if (!material && !visual.material_name.empty()) {
      material = urdf_.getMaterial(visual.material_name);
      if (!material)
        fail(source_,
             "link '" + linkName + "': material '" + visual.material_name + "' is not defined");
    }
    if (!material) return RobotVisual{}.rgba;
    return {material->color.r, material->color.g, material->color.b, material->color.a};
  }

  RobotJoint convertJoint(const urdf::Joint& joint) const {
    const std::string where = "joint '" + joint.name + "'";
    RobotJoint out;
    out.name = joint.name;
    out.origin = toIsometry(joint.parent_to_joint_origin_transform);
    switch (joint.type) {
      case urdf::Joint::REVOLUTE:
        out.type = RobotJoint::Type::Revolute;
        break;
      case urdf::Joint::CONTINUOUS:
        out.type = RobotJoint::Type::Continuous;
        break;
      case urdf::Joint::PRISMATIC:
        out.type = RobotJoint::Type::Prismatic;
        break;
      case urdf::Joint::FIXED:
        out.type = RobotJoint::Type::Fixed;
        return out;
      case urdf::Joint::FLOATING:
        fail(source_, where +
                          ": floating joints are not supported inside the tree (the root is "
                          "the floating base); expected revolute, continuous, prismatic or fixed");
      case urdf::Joint::PLANAR:
        fail(source_, where +
                          ": planar joints are not supported; expected revolute, continuous, "
                          "prismatic or fixed");
      default:
        fail(source_, where + ": unknown joint type");
    }
    if (joint.mimic) fail(source_, where + ": mimic joints are not supported");
    const Eigen::Vector3d axis = toVector(joint.axis);
    if (!(axis.norm() > 1e-12)) fail(source_, where + ": axis must not be zero");
    out.axis = axis.normalized();
    if (out.type == RobotJoint::Type::Continuous) {
      out.lower = -std::numeric_limits<double>::infinity();
      out.upper = std::numeric_limits<double>::infinity();
    } else {
      if (!joint.limits) fail(source_, where + ": a <limit> with lower and upper is required");
      out.lower = joint.limits->lower;
      out.upper = joint.limits->upper;
      if (!(out.lower <= out.upper))
        fail(source_, where + ": lower limit " + std::to_string(out.lower) +
                          " is above upper limit " + std::to_string(out.upper));
    }
    if (joint.limits) {
      out.velocity = joint.limits->velocity;
      out.effort = joint.limits->effort;
    }
    return out;
  }

  const urdf::ModelInterface& urdf_;
  std::filesystem::path folder_;
  std::string source_;
  std::unordered_map<std::string, int> jointOrder_;
};

/// Checks the XML (so a malformed file gets its line number) and returns each joint's position
/// among the <joint> elements.
std::unordered_map<std::string, int> readJointOrder(const std::string& xml,
                                                    const std::string& source) {
  TiXmlDocument document;
  document.Parse(xml.c_str());
  if (document.Error())
    fail(source + ":" + std::to_string(document.ErrorRow()),
         std::string("malformed XML: ") + document.ErrorDesc());
  const TiXmlElement* robot = document.RootElement();
  if (!robot || robot->ValueStr() != "robot")
    fail(source, "not a URDF: the root element must be <robot>");
  std::unordered_map<std::string, int> order;
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    if (const char* name = joint->Attribute("name"))
      order.emplace(name, static_cast<int>(order.size()));
  }
  return order;
}

/// The URDF alone, without a profile.
RobotModel readUrdf(const std::filesystem::path& urdf) {
  const std::string source = urdf.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(urdf, error)) fail(source, "no such file");
  std::ifstream in(urdf, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) fail(source, "cannot read the file");
  return RobotModel::parse(text.str(), urdf.parent_path(), source);
}

}  // namespace

RobotModel RobotModel::load(const std::filesystem::path& urdf) {
  RobotModel model = readUrdf(urdf);
  std::error_code error;
  if (const std::filesystem::path profile = profileFileFor(urdf);
      std::filesystem::is_regular_file(profile, error))
    model.profile_ = loadRobotProfile(profile, model);
  return model;
}

RobotModel RobotModel::load(const std::filesystem::path& urdf,
                            const std::filesystem::path& profile) {
  RobotModel model = readUrdf(urdf);
  model.profile_ = loadRobotProfile(profile, model);
  return model;
}

RobotModel RobotModel::parse(const std::string& xml, const std::filesystem::path& folder,
                             const std::string& source) {
  std::unordered_map<std::string, int> jointOrder = readJointOrder(xml, source);
  urdf::ModelInterfaceSharedPtr urdf;
  try {
    urdf = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    fail(source, std::string("not a valid URDF: ") + e.what());
  }
  if (!urdf || !urdf->getRoot())
    fail(source, "not a valid URDF (urdfdom could not build a robot from it)");

  RobotModel model;
  model.source_ = source;
  ModelBuilder builder(*urdf, folder, source, std::move(jointOrder));
  builder.addSubtree(*urdf->getRoot(), -1, model.links_, model.joints_);

  for (RobotJoint& joint : model.joints_) {
    if (joint.type == RobotJoint::Type::Fixed) continue;
    joint.qIndex = static_cast<int>(model.jointNames_.size());
    model.jointNames_.push_back(joint.name);
  }
  model.lower_.resize(model.dof());
  model.upper_.resize(model.dof());
  for (const RobotJoint& joint : model.joints_) {
    if (joint.qIndex < 0) continue;
    model.lower_[joint.qIndex] = joint.lower;
    model.upper_[joint.qIndex] = joint.upper;
  }
  for (const RobotLink& link : model.links_) model.totalMass_ += link.mass;
  return model;
}

int RobotModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

int RobotModel::jointIndex(const std::string& name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace pivot
