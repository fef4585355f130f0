#pragma once

#include <functional>

#include <string>

#include "motion/FootstepPlanner.h"
#include "motion/Motion.h"
#include "robot/RobotModel.h"
#include "scene/Scene.h"

namespace pivot {

class CollisionWorld;

/// What a motion must satisfy (issue 6's checks).
struct MotionCheckSettings {
  /// While grasped, each hand stays this close to its contact point on the box, m.
  double hand_tolerance_m = 0.01;
  /// A contact point is on a side face of the box: this close to the face's plane, m.
  double face_tolerance_m = 0.01;
  /// The cart-table ZMP stays this far inside the support polygon, m.
  double zmp_margin_m = 0.01;
  /// A support foot moves less than this while it supports, m and rad.
  double foot_slip_m = 1e-4;
  double foot_slip_rad = 1e-3;
  /// The stored CoM agrees with the one computed from the frame's configuration, m.
  double com_tolerance_m = 1e-5;
  /// The ZMP polygon and the floor checks use the sole rectangle of the robot's profile.
  /// Height of the prism that stands for a foot in the collision checks, m.
  double foot_height = 0.12;
  /// Whether a link's collision shape touching an obstacle, the box (beyond the hands) or
  /// another link fails the motion. Off, the contacts are only counted and reported (to look
  /// at a motion in a scene changed after planning).
  bool link_contacts_fail = true;
};

/// How often the robot's links touch something in 3D over a motion, and the first time.
struct LinkContacts {
  int frames = 0;
  /// "t = 12.34 s: RARM_LINK3 touches a_1s"; empty when frames is 0.
  std::string first;
};

/// The checks' figures over a whole motion and the first violation, if any.
struct MotionCheckReport {
  bool ok = true;
  /// The first violation: "t = 12.34 s (frame 1234): ..."; empty when ok.
  std::string message;
  int frame = -1;  ///< of the first violation
  double max_hand_error_m = 0.0;
  double min_zmp_margin_m = 0.0;
  int joint_limit_violations = 0;
  double max_foot_slip_m = 0.0;
  double max_com_error_m = 0.0;
  int grasp_periods = 0;
  int box_checks = 0;   ///< box poses checked against the obstacles
  int foot_checks = 0;  ///< sole poses checked against the obstacles and the box
  /// A link touching an obstacle, the box (the links from the wrists on may) or another link
  /// (links at most two joints apart, or touching in half-sitting, may).
  LinkContacts obstacle_contacts;
  LinkContacts box_contacts;
  LinkContacts self_contacts;
};

/// Checks a motion on its own (nothing from the generator but the file's content): from each
/// frame's configuration (forward kinematics of `model`, whose joints must be the motion's
/// joint_names) it checks that, while grasped, each hand stays within hand_tolerance_m of a
/// contact point fixed on a side face of the box; that feet in support do not move; that no
/// joint leaves its limits; that the cart-table ZMP of the frames' CoM (cartTableZmp) stays
/// inside the support polygon of the feet in contact with zmp_margin_m to spare; that the box,
/// set flat about its supporting edge, and the soles are clear of the obstacles (the soles also
/// of the box). The box is checked at every frame where it moved more than a millimetre, the
/// soles where they moved. At every frame it also measures, in 3D, the links' collision shapes
/// touching the obstacles, the box and each other (RobotBody); those fail the motion when
/// link_contacts_fail (the default). `model` must have a profile (RobotProfile).
/// `keepGoing`, when given, is asked now and then with the share of frames checked; when it
/// says no, the report so far is returned with ok false and message "stopped".
MotionCheckReport checkMotion(const Scene& scene, const CollisionWorld& world,
                              const RobotModel& model, const Motion& motion,
                              const MotionCheckSettings& settings = {},
                              const std::function<bool(double done)>& keepGoing = {});

/// The links that touch something at `frame` (an obstacle, the box beyond the hands, another
/// link; as checkMotion counts them), a mask over `model`'s links, for a viewer to show. All
/// false when the motion's joints are not the model's or the model is not HRP-2-like.
std::vector<bool> linksInContact(const Scene& scene, const CollisionWorld& world,
                                 const RobotModel& model, const Motion& motion,
                                 const MotionFrame& frame);

/// "links touch obstacles in 944 frames, the box in 0, each other in 3419" from a motion's
/// summary; empty when no link touches anything.
std::string describeLinkContacts(const MotionSummary& summary);

/// The box's footprint pose: the 3D box pose rotated back about its lowest bottom edge until it
/// stands flat, as a pose on the floor.
Pose2 flatBoxPose(const Eigen::Isometry3d& box, double sx, double sy, double sz);

}  // namespace pivot
