#include "robot/RobotProfile.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "robot/Kinematics.h"
#include "robot/RobotModel.h"
#include "scene/JsonReader.h"

namespace pivot {

namespace {

constexpr const char* kFormat = "pivot-robot-profile/1";

int linkNamed(const RobotModel& model, const JsonReader& r) {
  const std::string name = r.string();
  const int link = model.linkIndex(name);
  if (link < 0) r.fail("the robot model has no link '" + name + "'");
  return link;
}

int jointNamed(const RobotModel& model, const JsonReader& r) {
  const std::string name = r.string();
  const int joint = model.jointIndex(name);
  if (joint < 0) r.fail("the robot model has no joint '" + name + "'");
  const int q = model.joints()[static_cast<std::size_t>(joint)].qIndex;
  if (q < 0) r.fail("joint '" + name + "' does not move");
  return q;
}

/// A [left, right] pair of links.
std::array<int, 2> linkPair(const RobotModel& model, const JsonReader& r) {
  r.expectArray(2);
  return {linkNamed(model, r.at(std::size_t{0})), linkNamed(model, r.at(std::size_t{1}))};
}

/// The movable joints from the root down to `link`.
void addChain(const RobotModel& model, int link, std::vector<int>& joints) {
  while (link > 0) {
    const RobotJoint& joint = model.joints()[static_cast<std::size_t>(
        model.links()[static_cast<std::size_t>(link)].parentJoint)];
    if (joint.qIndex >= 0 && std::find(joints.begin(), joints.end(), joint.qIndex) == joints.end())
      joints.push_back(joint.qIndex);
    link = joint.parentLink;
  }
}

/// The sole rectangle under `sole`: the collision box of the sole frame's link, or of its
/// parent, whose bottom face lies on the sole frame's plane, aligned with it and centred on it.
std::optional<std::array<double, 2>> soleFromCollisions(const RobotModel& model, int sole) {
  constexpr double kTolerance = 1e-3;
  const RobotLink& soleLink = model.links()[static_cast<std::size_t>(sole)];
  std::vector<std::pair<int, Eigen::Isometry3d>> candidates{{sole, Eigen::Isometry3d::Identity()}};
  if (soleLink.parentJoint >= 0) {
    const RobotJoint& joint = model.joints()[static_cast<std::size_t>(soleLink.parentJoint)];
    if (joint.type == RobotJoint::Type::Fixed)
      candidates.emplace_back(joint.parentLink, joint.origin);
  }
  for (const auto& [link, soleInLink] : candidates) {
    for (const RobotVisual& c : model.links()[static_cast<std::size_t>(link)].collisions) {
      if (c.shape != RobotVisual::Shape::Box) continue;
      const Eigen::Isometry3d box = soleInLink.inverse() * c.origin;  // in the sole frame
      const Eigen::Matrix3d& r = box.linear();
      const bool aligned = r.isApprox(Eigen::Matrix3d::Identity(), kTolerance);
      const Eigen::Vector3d& t = box.translation();
      if (aligned && std::abs(t.z() - c.size.z() / 2.0) < kTolerance &&
          std::abs(t.x()) < kTolerance && std::abs(t.y()) < kTolerance)
        return std::array<double, 2>{c.size.x(), c.size.y()};
    }
  }
  return std::nullopt;
}

}  // namespace

RobotProfile loadRobotProfile(const std::filesystem::path& file, const RobotModel& model) {
  const Json doc = parseJsonFile(file);
  const JsonReader root(doc, file.string());
  root.expectObject();
  if (const std::string format = root.at("format").string(); format != kFormat)
    root.at("format").fail("unknown format \"" + format + "\", expected \"" + kFormat + "\"");

  RobotProfile p;
  if (const auto name = root.find("name")) p.name = name->string();

  const JsonReader links = root.at("links");
  links.expectObject();
  p.soles = linkPair(model, links.at("soles"));
  p.hands = linkPair(model, links.at("hands"));
  p.shoulders = linkPair(model, links.at("shoulders"));
  p.elbows = linkPair(model, links.at("elbows"));
  p.wrists = linkPair(model, links.at("wrists"));
  p.knees = linkPair(model, links.at("knees"));
  p.chest = linkNamed(model, links.at("chest"));

  const JsonReader joints = root.at("joints");
  joints.expectObject();
  if (const auto locked = joints.find("locked")) {
    const std::size_t n = locked->expectArray();
    for (std::size_t i = 0; i < n; ++i) p.locked.push_back(jointNamed(model, locked->at(i)));
  }
  if (const auto yaw = joints.find("chest_yaw")) p.chest_yaw = jointNamed(model, *yaw);
  if (const auto pitch = joints.find("chest_pitch")) p.chest_pitch = jointNamed(model, *pitch);
  for (int sole : p.soles) addChain(model, sole, p.legs);
  std::sort(p.legs.begin(), p.legs.end());

  const JsonReader standing = root.at("standing");
  standing.expectObject();
  p.waist_height = standing.at("waist_height").positive();
  p.standing = Eigen::VectorXd::Zero(model.dof());
  const JsonReader posture = standing.at("posture_deg");
  posture.expectObject();
  for (const auto& [name, value] : posture.value().items()) {
    const JsonReader angle = posture.at(name);
    const int joint = model.jointIndex(name);
    if (joint < 0) angle.fail("the robot model has no joint '" + name + "'");
    const RobotJoint& j = model.joints()[static_cast<std::size_t>(joint)];
    if (j.qIndex < 0) angle.fail("joint '" + name + "' does not move");
    p.standing[j.qIndex] = angle.inRange(-360.0, 360.0) * std::numbers::pi / 180.0;
  }

  const JsonReader planning = root.at("planning");
  planning.expectObject();
  readRobotVolumes(planning, p.volumes, true);

  const JsonReader body = root.at("body");
  body.expectObject();
  if (const auto sole = body.find("sole")) {
    sole->expectArray(2);
    p.sole_length = sole->at(std::size_t{0}).positive();
    p.sole_width = sole->at(std::size_t{1}).positive();
  } else {
    for (int side = 0; side < 2; ++side) {
      const auto found = soleFromCollisions(model, p.soles[static_cast<std::size_t>(side)]);
      const std::string name =
          model.links()[static_cast<std::size_t>(p.soles[static_cast<std::size_t>(side)])].name;
      if (!found)
        body.fail("no \"sole\" [length, width], and no collision box of '" + name +
                  "' or its link lies flat under it, centred, to take it from");
      if (side == 1 && ((*found)[0] != p.sole_length || (*found)[1] != p.sole_width))
        body.fail("no \"sole\" [length, width], and the two soles' collision boxes differ");
      p.sole_length = (*found)[0];
      p.sole_width = (*found)[1];
    }
  }
  const JsonReader com = body.at("com_height");
  com.expectObject();
  p.holding_com_height = com.at("holding").positive();
  p.walking_com_height = com.at("walking").positive();
  p.contact_height = body.at("contact_height").positive();
  const JsonReader palm = body.at("palm_normal");
  palm.expectArray(3);
  for (int i = 0; i < 3; ++i) p.palm_normal[i] = palm.at(static_cast<std::size_t>(i)).number();
  if (p.palm_normal.norm() < 1e-9) palm.fail("must not be the zero vector");
  p.palm_normal.normalize();
  const JsonReader clearances = body.at("clearances");
  clearances.expectObject();
  p.elbow_clearance = clearances.at("elbow").nonNegative();
  p.wrist_clearance = clearances.at("wrist").nonNegative();
  p.knee_clearance = clearances.at("knee").nonNegative();

  // The step width is where the legs put the soles when the robot stands.
  const std::vector<Eigen::Isometry3d> poses =
      forwardKinematics(model, Eigen::Isometry3d::Identity(), p.standing);
  const Eigen::Vector3d left = poses[static_cast<std::size_t>(p.soles[0])].translation();
  const Eigen::Vector3d right = poses[static_cast<std::size_t>(p.soles[1])].translation();
  p.step_width = left.y() - right.y();
  if (!(p.step_width > 0.0))
    standing.fail("the left sole stands " + std::to_string(p.step_width) +
                  " m to the left of the right one: expected it on the left");
  return p;
}

}  // namespace pivot
