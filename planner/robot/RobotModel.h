#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "robot/RobotProfile.h"

namespace pivot {

/// One visual or collision shape of a link, in the link's frame.
struct RobotVisual {
  enum class Shape { Box, Cylinder, Sphere, Mesh };
  Shape shape = Shape::Box;
  /// Box: x, y, z; cylinder: radius, length, 0 (axis along z); sphere: radius, 0, 0; mesh: 0.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /// Mesh file on disk (relative names are resolved against the URDF's folder); empty otherwise.
  std::filesystem::path mesh;
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  /// The shape's pose in the link frame.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  /// From the URDF material (inline or named at top level); light grey when there is none.
  std::array<float, 4> rgba = {0.8f, 0.8f, 0.8f, 1.0f};
};

/// A rigid body of the robot with its shapes and mass properties.
struct RobotLink {
  std::string name;
  /// The joint whose child this link is; -1 for the root.
  int parentJoint = -1;
  std::vector<RobotVisual> visuals;
  std::vector<RobotVisual> collisions;
  /// 0 for a link without an inertial (frames such as soles and hands).
  double mass = 0.0;
  /// Centre of mass in the link frame.
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// Inertia tensor about the centre of mass, in the link's axes.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// A joint between two links. The child link's frame is the joint frame: parent frame * origin *
/// motion(q), where the motion is a rotation about `axis` or a translation along it.
struct RobotJoint {
  std::string name;
  enum class Type { Revolute, Continuous, Prismatic, Fixed };
  Type type = Type::Fixed;
  int parentLink = -1;
  int childLink = -1;
  /// The joint frame in the parent link's frame at q = 0.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  /// Unit axis in the joint frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  /// Position limits (rad or m; continuous joints: -inf, +inf; fixed: 0, 0).
  double lower = 0.0;
  double upper = 0.0;
  double velocity = 0.0;
  double effort = 0.0;
  /// Index in the configuration vector q for movable joints; -1 for fixed joints.
  int qIndex = -1;
};

/// A robot's kinematic tree read from a URDF, in plain structs. Links and joints are stored in
/// depth-first order from the root (a parent before its children; children in the order their
/// joints appear in the file), and movable joints take their q index in that same order.
class RobotModel {
 public:
  /// Reads a URDF file, and its profile when profileFileFor(urdf) exists. Throws InputError
  /// "file: what is wrong" for a missing or unreadable file, malformed XML, an invalid URDF, a
  /// missing mesh file, an unsupported joint type or a profile that does not fit the model.
  static RobotModel load(const std::filesystem::path& urdf);
  /// The same with the profile read from `profile` instead of from beside the URDF.
  static RobotModel load(const std::filesystem::path& urdf, const std::filesystem::path& profile);
  /// Parses URDF text; mesh names are resolved against `folder` and errors name `source`.
  static RobotModel parse(const std::string& xml, const std::filesystem::path& folder,
                          const std::string& source = "URDF text");

  const std::vector<RobotLink>& links() const { return links_; }
  const std::vector<RobotJoint>& joints() const { return joints_; }
  /// The root link (the floating base); always links()[0].
  const RobotLink& rootLink() const { return links_.front(); }
  /// Index of the link with this name in links(); -1 when there is none.
  int linkIndex(const std::string& name) const;
  /// Index of the joint with this name in joints(); -1 when there is none.
  int jointIndex(const std::string& name) const;
  /// Number of movable joints, the size of q.
  int dof() const { return static_cast<int>(jointNames_.size()); }
  /// Names of the movable joints in q order (depth-first order of the tree).
  const std::vector<std::string>& jointNames() const { return jointNames_; }
  /// Lower position limits in q order (-inf for continuous joints).
  const Eigen::VectorXd& lowerLimits() const { return lower_; }
  /// Upper position limits in q order (+inf for continuous joints).
  const Eigen::VectorXd& upperLimits() const { return upper_; }
  /// Sum of the links' masses.
  double totalMass() const { return totalMass_; }

  /// What the pipeline needs beyond the URDF (RobotProfile): load() reads the profile file
  /// beside the URDF when there is one. Null when the model has none.
  const RobotProfile* profile() const { return profile_ ? &*profile_ : nullptr; }
  /// Where the model was read from (the URDF file, or parse's `source`).
  const std::string& source() const { return source_; }

 private:
  RobotModel() = default;

  std::vector<RobotLink> links_;
  std::vector<RobotJoint> joints_;
  std::vector<std::string> jointNames_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  double totalMass_ = 0.0;
  std::optional<RobotProfile> profile_;
  std::string source_;
};

}  // namespace pivot
