#include "motion/MotionCheck.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "collision/CollisionWorld.h"
#include "motion/BoxHold.h"
#include "motion/Fixed.h"
#include "motion/ZmpPreviewControl.h"
#include "robot/Kinematics.h"
#include "robot/RobotBody.h"
#include "robot/Standing.h"

namespace pivot {

namespace {

// Poses that moved less than this since their last collision check are not checked again, m.
constexpr double kRecheckDistance = 1e-3;
// Joint positions may sit this far past a limit (rounding in a file), rad.
constexpr double kLimitSlack = 1e-6;

// Which face of the box a point in the box frame lies on: axis (0 x, 1 y, 2 z) and side (+-1),
// or nothing when it is not within `tolerance` of a face's plane and inside the face.
struct Face {
  int axis = 0;
  int side = 1;
};
std::optional<Face> faceOf(const Eigen::Vector3d& c, const Eigen::Vector3d& half,
                           double tolerance) {
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(std::abs(c[axis]) - half[axis]) > tolerance) continue;
    bool inside = true;
    for (int other = 0; other < 3; ++other)
      if (other != axis && std::abs(c[other]) > half[other] + tolerance) inside = false;
    if (inside) return Face{axis, c[axis] > 0.0 ? 1 : -1};
  }
  return std::nullopt;
}

}  // namespace

std::vector<bool> linksInContact(const Scene& scene, const CollisionWorld& world,
                                 const RobotModel& model, const Motion& motion,
                                 const MotionFrame& frame) {
  std::vector<bool> touching(model.links().size(), false);
  const int hands[2] = {model.linkIndex(motion.links.left_hand),
                        model.linkIndex(motion.links.right_hand)};
  if (!model.profile() || motion.joint_names != model.jointNames() ||
      frame.q.size() != model.dof() || hands[0] < 0 || hands[1] < 0)
    return touching;
  const RobotBody body = standingBody(model);
  Solid box;
  box.size = {scene.object_sx, scene.object_sy, scene.object_sz};
  box.pose = frame.object;
  body.markContacts(world, box, wristsOn(model, body, {hands[0], hands[1]}),
                    forwardKinematics(model, frame.base, frame.q), touching);
  return touching;
}

std::string describeLinkContacts(const MotionSummary& s) {
  if (s.link_obstacle_contact_frames == 0 && s.link_box_contact_frames == 0 &&
      s.self_contact_frames == 0)
    return {};
  return "links touch obstacles in " + std::to_string(s.link_obstacle_contact_frames) +
         " frames, the box in " + std::to_string(s.link_box_contact_frames) + ", each other in " +
         std::to_string(s.self_contact_frames);
}

Pose2 flatBoxPose(const Eigen::Isometry3d& box, double sx, double sy, double sz) {
  const Eigen::Vector3d zb = box.linear().col(2);
  Eigen::Isometry3d flat = box;
  const Eigen::Vector3d axis = zb.cross(Eigen::Vector3d::UnitZ());
  const double s = axis.norm();
  if (s > 1e-12) {
    // Rotate back about the lowest bottom corner: on the supporting edge, whose direction is
    // the tilt's axis.
    Eigen::Vector3d lowest = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    for (double u : {-0.5, 0.5})
      for (double v : {-0.5, 0.5}) {
        const Eigen::Vector3d corner = box * Eigen::Vector3d(u * sx, v * sy, -0.5 * sz);
        if (corner.z() < lowest.z()) lowest = corner;
      }
    const Eigen::AngleAxisd back(std::atan2(s, zb.z()), axis / s);
    flat = Eigen::Translation3d(lowest) * back * Eigen::Translation3d(-lowest) * box;
  }
  return floorPose(flat);
}

MotionCheckReport checkMotion(const Scene& scene, const CollisionWorld& world,
                              const RobotModel& model, const Motion& motion,
                              const MotionCheckSettings& s,
                              const std::function<bool(double done)>& keepGoing) {
  MotionCheckReport report;
  report.min_zmp_margin_m = std::numeric_limits<double>::infinity();
  auto fail = [&](std::size_t frame, const std::string& what) {
    if (!report.ok) return;
    report.ok = false;
    report.frame = static_cast<int>(frame);
    report.message = "t = " + fixed(motion.frames[frame].t, 2) + " s (frame " +
                     std::to_string(frame) + "): " + what;
  };
  if (motion.joint_names != model.jointNames()) {
    report.ok = false;
    report.message = "the motion's joint names are not the robot model's";
    return report;
  }
  const int soles[2] = {model.linkIndex(motion.links.left_sole),
                        model.linkIndex(motion.links.right_sole)};
  const int hands[2] = {model.linkIndex(motion.links.left_hand),
                        model.linkIndex(motion.links.right_hand)};
  if (soles[0] < 0 || soles[1] < 0 || hands[0] < 0 || hands[1] < 0) {
    report.ok = false;
    report.message = "the motion's sole or hand links are not in the robot model";
    return report;
  }
  const std::size_t n = motion.frames.size();
  if (n == 0) {
    report.min_zmp_margin_m = 0.0;
    return report;
  }

  const RobotProfile& robot = profileOf(model);
  const Assembly boxAssembly = objectAssembly(scene);
  const Assembly footAssembly = makeAssembly(
      {PrismPart{{0.0, 0.0, 0.0}, robot.sole_length, robot.sole_width, s.foot_height}});
  const Eigen::Vector3d half(scene.object_sx / 2.0, scene.object_sy / 2.0, scene.object_sz / 2.0);
  const Eigen::VectorXd& lower = model.lowerLimits();
  const Eigen::VectorXd& upper = model.upperLimits();
  FootstepSettings feetShape;
  feetShape.sole_length = robot.sole_length;
  feetShape.sole_width = robot.sole_width;

  std::vector<Eigen::Isometry3d> poses;
  // Where the hands hold the box, per grasped frame, for its forces in the ZMP.
  std::vector<std::optional<std::array<Eigen::Vector3d, 2>>> handsAt(n);
  // The links' shapes in 3D; pairs that touch standing are not self-contact, and the
  // hands (the links from the wrist on, whose frames hold the box) may touch the box.
  const RobotBody body = standingBody(model);
  const std::vector<bool> holding = wristsOn(model, body, {hands[0], hands[1]});
  Solid boxSolid;
  boxSolid.size = {scene.object_sx, scene.object_sy, scene.object_sz};

  std::vector<Eigen::Vector3d> coms(n);
  std::vector<Stance> stances(n);
  std::array<Eigen::Isometry3d, 2> anchor;
  std::array<bool, 2> wasSupport{false, false};
  std::array<Eigen::Vector3d, 2> contact;
  std::optional<Pose2> lastBox;
  std::array<std::optional<Pose2>, 2> lastFoot;
  bool wasGrasp = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (keepGoing && i % 100 == 0 && !keepGoing(static_cast<double>(i) / n)) {
      report.ok = false;
      report.message = "stopped";
      return report;
    }
    const MotionFrame& f = motion.frames[i];
    if (f.q.size() != model.dof()) {
      fail(i, "q has " + std::to_string(f.q.size()) + " values for " + std::to_string(model.dof()) +
                  " joints");
      return report;
    }
    forwardKinematics(model, f.base, f.q, poses);
    coms[i] = f.com;
    const double comError = (centerOfMass(model, poses) - f.com).norm();
    report.max_com_error_m = std::max(report.max_com_error_m, comError);
    if (comError > s.com_tolerance_m)
      fail(i, "the stored CoM is " + fixed(comError * 1000.0, 3) + " mm from the configuration's");
    for (int j = 0; j < model.dof(); ++j) {
      if (f.q[j] >= lower[j] - kLimitSlack && f.q[j] <= upper[j] + kLimitSlack) continue;
      ++report.joint_limit_violations;
      fail(i, "joint " + model.jointNames()[static_cast<std::size_t>(j)] + " at " +
                  fixed(f.q[j], 4) + " rad is outside [" + fixed(lower[j], 4) + ", " +
                  fixed(upper[j], 4) + "]");
    }

    // Feet: support feet flat on the floor and still.
    const std::array<bool, 2> support{f.support != Support::Right, f.support != Support::Left};
    for (int foot = 0; foot < 2; ++foot) {
      const Eigen::Isometry3d& sole = poses[soles[foot]];
      stances[i].foot(foot == 0 ? Foot::Left : Foot::Right) = floorPose(sole);
      if (!support[foot]) {
        wasSupport[foot] = false;
        continue;
      }
      const char* name = foot == 0 ? "left" : "right";
      const double lift = std::abs(sole.translation().z());
      const double tilt = std::acos(std::clamp(sole.linear()(2, 2), -1.0, 1.0));
      if (lift > s.foot_slip_m || tilt > s.foot_slip_rad)
        fail(i, std::string("the ") + name + " support foot is " + fixed(lift * 1000.0, 2) +
                    " mm off the floor and tilted " + fixed(tilt, 4) + " rad");
      if (!wasSupport[foot]) {
        anchor[foot] = sole;
        wasSupport[foot] = true;
      }
      const double slip = (sole.translation() - anchor[foot].translation()).norm();
      const double turn =
          Eigen::AngleAxisd(sole.linear() * anchor[foot].linear().transpose()).angle();
      report.max_foot_slip_m = std::max(report.max_foot_slip_m, slip);
      if (slip > s.foot_slip_m || turn > s.foot_slip_rad)
        fail(i, std::string("the ") + name + " support foot slipped " + fixed(slip * 1000.0, 3) +
                    " mm, " + fixed(turn, 4) + " rad");
    }

    // Hands: fixed contact points on two opposite side faces while grasped.
    if (f.grasp) {
      const Eigen::Isometry3d inverse = f.object.inverse();
      if (!wasGrasp) {
        ++report.grasp_periods;
        std::array<std::optional<Face>, 2> faces;
        for (int h = 0; h < 2; ++h) {
          contact[h] = inverse * poses[hands[h]].translation();
          faces[h] = faceOf(contact[h], half, s.face_tolerance_m);
        }
        if (!faces[0] || !faces[1])
          fail(i, std::string("the ") + (faces[0] ? "right" : "left") +
                      " hand grasps the box away from its faces");
        else if (faces[0]->axis != faces[1]->axis || faces[0]->side == faces[1]->side ||
                 faces[0]->axis == 2)
          fail(i, "the hands do not hold two opposite side faces of the box");
      }
      handsAt[i] = {poses[hands[0]].translation(), poses[hands[1]].translation()};
      for (int h = 0; h < 2; ++h) {
        const double error = (f.object * contact[h] - poses[hands[h]].translation()).norm();
        report.max_hand_error_m = std::max(report.max_hand_error_m, error);
        if (error > s.hand_tolerance_m)
          fail(i, std::string("the ") + (h == 0 ? "left" : "right") + " hand is " +
                      fixed(error * 100.0, 2) + " cm from its contact point on the box");
      }
    }
    wasGrasp = f.grasp;

    // Every link against the obstacles, the box and the other links, in 3D.
    boxSolid.pose = f.object;
    const auto count = [&](const std::optional<BodyContact>& c, LinkContacts& contacts) {
      if (!c) return;
      const std::string what = c->link + " touches " + c->other;
      if (contacts.frames++ == 0) contacts.first = "t = " + fixed(f.t, 2) + " s: " + what;
      if (s.link_contacts_fail) fail(i, what);
    };
    count(body.obstacleContact(world, poses), report.obstacle_contacts);
    count(body.solidContact(boxSolid, "the box", poses, holding), report.box_contacts);
    count(body.selfContact(poses), report.self_contacts);

    // The box and the soles against the obstacles (the soles also against the box).
    const Pose2 box = flatBoxPose(f.object, scene.object_sx, scene.object_sy, scene.object_sz);
    if (!lastBox || planarDistance(*lastBox, box) > kRecheckDistance ||
        angleDistance(*lastBox, box) * std::hypot(half.x(), half.y()) > kRecheckDistance) {
      lastBox = box;
      ++report.box_checks;
      if (world.collides(boxAssembly, box))
        fail(i, "the box touches " + world.nearestObstacle(boxAssembly, box));
    }
    const PrismPart boxPrism = objectPrismAt(scene, box);
    for (int foot = 0; foot < 2; ++foot) {
      const Pose2& p = stances[i].foot(foot == 0 ? Foot::Left : Foot::Right);
      std::optional<Pose2>& last = lastFoot[static_cast<std::size_t>(foot)];
      if (last && planarDistance(*last, p) <= kRecheckDistance &&
          angleDistance(*last, p) * robot.sole_length <= kRecheckDistance)
        continue;
      last = p;
      ++report.foot_checks;
      if (world.collides(footAssembly, p, &boxPrism))
        fail(i, std::string("the ") + (foot == 0 ? "left" : "right") + " foot touches " +
                    world.nearestObstacle(footAssembly, p, &boxPrism));
    }
  }

  // The ZMP inside the support polygon: the cart-table ZMP of the CoM trajectory, moved by the
  // forces with which the hands hold the box (BoxHold) while they do.
  std::vector<Eigen::Vector2d> zmp = cartTableZmp(coms, motion.dt);
  const Eigen::Vector3d size(scene.object_sx, scene.object_sy, scene.object_sz);
  for (std::size_t i = 0; i < n; ++i) {
    const MotionFrame& f = motion.frames[i];
    if (handsAt[i] && motion.box_mass_kg > 0.0) {
      const auto& h = *handsAt[i];
      zmp[i] = zmpWithHands(zmp[i], model.totalMass(), h,
                            holdingForce(f.object, size, motion.box_mass_kg, (h[0] + h[1]) / 2.0));
    }
    const double stored = (f.zmp - zmp[i]).norm();
    if (stored > 1e-3)
      fail(i, "the stored ZMP is " + fixed(stored * 1000.0, 1) +
                  " mm from the ZMP of the CoM and the hands' forces");
    const std::vector<Eigen::Vector2d> polygon = supportPolygon(
        stances[i], f.support != Support::Right, f.support != Support::Left, feetShape);
    const double margin = polygonMargin(polygon, zmp[i]);
    report.min_zmp_margin_m = std::min(report.min_zmp_margin_m, margin);
    if (margin < s.zmp_margin_m)
      fail(i, "the ZMP is " + fixed(margin * 100.0, 2) + " cm inside the " +
                  supportName(f.support) + " support polygon (at least " +
                  fixed(s.zmp_margin_m * 100.0, 1) + " cm)");
  }
  return report;
}

}  // namespace pivot
