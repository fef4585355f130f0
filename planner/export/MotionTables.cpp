#include "export/MotionTables.h"

#include <algorithm>
#include <array>

#include <Eigen/Geometry>

#include "error/InputError.h"
#include "robot/Kinematics.h"
#include "scene/NumberText.h"

namespace pivot {

namespace {

constexpr int kDigits = 6;     // as the motion file: 1 micrometre, 1 microradian
constexpr int kComDigits = 9;  // as the motion file

void cell(std::string& out, double x, int digits = kDigits) {
  out += ',';
  appendNumber(out, x, digits);
}

void poseCells(std::string& out, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  for (int i = 0; i < 3; ++i) cell(out, pose.translation()[i]);
  for (double c : {q.w(), q.x(), q.y(), q.z()}) cell(out, c);
}

void pose2Cells(std::string& out, const Pose2& p) {
  cell(out, p.x);
  cell(out, p.y);
  cell(out, p.yaw);
}

bool supports(Support support, Foot foot) {
  return support == Support::Double || (support == Support::Left) == (foot == Foot::Left);
}

}  // namespace

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

MotionContacts motionContacts(const RobotModel& model, const Motion& motion,
                              const FootstepSettings& sole) {
  if (model.jointNames() != motion.joint_names)
    throw InputError("the robot model's joints are not the motion's joint_names");
  const std::array<int, 2> soles{model.linkIndex(motion.links.left_sole),
                                 model.linkIndex(motion.links.right_sole)};
  for (int i = 0; i < 2; ++i)
    if (soles[i] < 0)
      throw InputError("the robot model has no link '" +
                       (i == 0 ? motion.links.left_sole : motion.links.right_sole) +
                       "' (the motion's sole)");

  MotionContacts c;
  const std::size_t n = motion.frames.size();
  c.soles.resize(n);
  c.polygons.resize(n);
  c.zmp_margins.resize(n);
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t i = 0; i < n; ++i) {
    const MotionFrame& f = motion.frames[i];
    if (f.q.size() != model.dof())
      throw InputError("frame " + std::to_string(i) + " has " + std::to_string(f.q.size()) +
                       " joint values for " + std::to_string(model.dof()) + " joints");
    forwardKinematics(model, f.base, f.q, poses);
    c.soles[i].left = floorPose(poses[static_cast<std::size_t>(soles[0])]);
    c.soles[i].right = floorPose(poses[static_cast<std::size_t>(soles[1])]);
    c.polygons[i] = supportPolygon(c.soles[i], supports(f.support, Foot::Left),
                                   supports(f.support, Foot::Right), sole);
    c.zmp_margins[i] = polygonMargin(c.polygons[i], f.zmp);
  }

  // A step: a foot out of support from one frame until it supports again.
  for (Foot foot : {Foot::Left, Foot::Right}) {
    std::size_t i = 0;
    while (i < n) {
      if (supports(motion.frames[i].support, foot)) {
        ++i;
        continue;
      }
      const std::size_t lift = i;
      while (i < n && !supports(motion.frames[i].support, foot)) ++i;
      MotionFootstep step;
      step.foot = foot;
      step.lift_s = motion.frames[lift].t;
      step.from = c.soles[lift == 0 ? 0 : lift - 1].foot(foot);
      // A motion that ends with a foot in the air has the step end at its last frame.
      const std::size_t land = i < n ? i : n - 1;
      step.land_s = motion.frames[land].t;
      step.to = c.soles[land].foot(foot);
      c.footsteps.push_back(step);
    }
  }
  std::stable_sort(
      c.footsteps.begin(), c.footsteps.end(),
      [](const MotionFootstep& a, const MotionFootstep& b) { return a.lift_s < b.lift_s; });
  return c;
}

std::string motionFramesCsv(const Motion& motion, const MotionContacts& contacts) {
  std::string out = "t,phase,support,grasp,base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz";
  for (const std::string& joint : motion.joint_names) {
    out += ',';
    out += csvField(joint);
  }
  out +=
      ",box_x,box_y,box_z,box_qw,box_qx,box_qy,box_qz,com_x,com_y,com_z,zmp_x,zmp_y,"
      "zmp_margin,left_sole_x,left_sole_y,left_sole_yaw,right_sole_x,right_sole_y,"
      "right_sole_yaw\n";
  out.reserve(out.size() + motion.frames.size() * (16 * motion.joint_names.size() + 400));
  for (std::size_t i = 0; i < motion.frames.size(); ++i) {
    const MotionFrame& f = motion.frames[i];
    appendNumber(out, f.t, kDigits);
    out += ',';
    out += motionPhaseName(f.phase);
    out += ',';
    out += supportName(f.support);
    out += f.grasp ? ",1" : ",0";
    poseCells(out, f.base);
    for (Eigen::Index j = 0; j < f.q.size(); ++j) cell(out, f.q[j]);
    poseCells(out, f.object);
    for (int k = 0; k < 3; ++k) cell(out, f.com[k], kComDigits);
    cell(out, f.zmp.x());
    cell(out, f.zmp.y());
    cell(out, contacts.zmp_margins[i]);
    pose2Cells(out, contacts.soles[i].left);
    pose2Cells(out, contacts.soles[i].right);
    out += '\n';
  }
  return out;
}

std::string footstepsCsv(const MotionContacts& contacts) {
  std::string out = "step,foot,lift_t,land_t,from_x,from_y,from_yaw,to_x,to_y,to_yaw\n";
  for (std::size_t i = 0; i < contacts.footsteps.size(); ++i) {
    const MotionFootstep& s = contacts.footsteps[i];
    out += std::to_string(i);
    out += ',';
    out += footName(s.foot);
    cell(out, s.lift_s);
    cell(out, s.land_s);
    pose2Cells(out, s.from);
    pose2Cells(out, s.to);
    out += '\n';
  }
  return out;
}

std::string supportPolygonsCsv(const Motion& motion, const MotionContacts& contacts) {
  std::string out = "frame,t,support,vertex,x,y\n";
  for (std::size_t i = 0; i < motion.frames.size(); ++i) {
    const std::vector<Eigen::Vector2d>& polygon = contacts.polygons[i];
    for (std::size_t v = 0; v < polygon.size(); ++v) {
      out += std::to_string(i);
      cell(out, motion.frames[i].t);
      out += ',';
      out += supportName(motion.frames[i].support);
      out += ',';
      out += std::to_string(v);
      cell(out, polygon[v].x());
      cell(out, polygon[v].y());
      out += '\n';
    }
  }
  return out;
}

std::string motionEventsCsv(const Motion& motion) {
  std::string out = "t,type,detail\n";
  for (const MotionEvent& e : motion.events) {
    appendNumber(out, e.t, kDigits);
    out += ',';
    out += motionEventName(e.type);
    out += ',';
    out += csvField(e.detail);
    out += '\n';
  }
  return out;
}

}  // namespace pivot
