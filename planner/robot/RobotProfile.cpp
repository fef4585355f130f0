#include "robot/RobotProfile.h"

#include <algorithm>
#include <numbers>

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

}  // namespace

std::filesystem::path profileFileFor(const std::filesystem::path& urdf) {
  std::filesystem::path file = urdf;
  file.replace_extension(".profile.json");
  return file;
}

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
  return p;
}

}  // namespace pivot
