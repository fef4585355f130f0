#pragma once

#include <array>
#include <functional>
#include <span>
#include <string>

#include <Eigen/Geometry>

#include "motion/FootstepPlanner.h"
#include "motion/Motion.h"
#include "motion/MotionCheck.h"
#include "motion/PivotingSequence.h"
#include "motion/WholeBodyIk.h"
#include "motion/ZmpPreviewControl.h"
#include "plan/Plan.h"
#include "robot/RobotModel.h"
#include "scene/Scene.h"
#include "settings/SettingsTable.h"

namespace pivot {

class CollisionWorld;

/// How a plan becomes a whole-body motion; docs/planner.md ("Whole-body motion") says why each
/// default is what it is.
struct MotionSettings {
  /// Frame period of the motion, s.
  double dt = 0.01;
  PivotingSettings pivoting;
  /// The gait; the sole rectangle and the step width in it are the robot profile's.
  FootstepSettings footsteps;
  /// The cart-table model (its period, weights and preview); the CoM heights, while the hands
  /// are at the box and while they are free, are the robot profile's.
  ZmpPreviewSettings zmp{.period = 0.005};
  WholeBodyIkSettings ik;
  MotionCheckSettings checks;
  /// Time of a pivot of pivoting.max_angle, s; smaller pivots take proportionally less.
  double pivot_time_s = 0.6;
  double min_pivot_time_s = 0.25;
  /// Time to tilt the box up onto its supporting edge, and to set it down, s.
  double tilt_time_s = 0.8;
  /// Time for the hands to reach the box from their rest place, or to leave it, s.
  double hands_time_s = 1.2;
  /// While holding, the feet stand this far ahead of the plan's robot pose, m. At 0 the robot
  /// stands where the plan certified it, and its knees stay out of the box when a pivot brings
  /// the box's near corner towards it; the chest leans to reach.
  double hold_offset = 0.0;
  /// During a transfer the robot steps once its stance is this far from where it should be.
  double step_trigger_m = 0.08;
  double step_trigger_rad = 0.1;
  /// The hands' contact points on the box's side faces are this far from the grasped face
  /// along the side face, m, at the profile's contact height.
  double contact_inset = 0.05;
  /// The hands approach and leave the faces along their normals from this far, m: a little, so
  /// that beside a wall the elbows stay inside the robot's holding volume.
  double hand_clearance = 0.03;
  /// Cost of moving the chest's yaw and pitch joints in the IK, relative to 1 for the others:
  /// a costly chest leaves reaching to the arms and balancing to the legs and waist, instead of
  /// swinging the heavy trunk with every sway of the pelvis.
  double chest_yaw_cost = 1000.0;
  double chest_pitch_cost = 10.0;
  /// Standing time before the first and after the last action, s: longer than the ZMP
  /// preview (1.6 s), so the CoM starts at rest and not with a jerk towards the first step.
  double rest_time_s = 2.0;
};

/// A motion, or why the plan cannot be executed.
struct MotionResult {
  bool ok = false;
  /// "segment 2 (transfer): sample 40 (s = 0.78 m): ..." when not ok.
  std::string message;
  int failed_segment = -1;  ///< -1 when the plan as a whole is refused
  /// The frames made, checked when ok; empty or partial when not.
  Motion motion;
  bool stopped = false;  ///< the progress callback asked to stop
  /// The checks' figures, when the frames were all made.
  MotionCheckReport checks;
};

/// The contact points of the hands on the box for a grasp, in the box's frame: [0] left hand
/// (on the side face to the robot's left), [1] right; and the palms' normals there (pointing
/// into the box).
struct HandContacts {
  std::array<Eigen::Vector3d, 2> points;
  std::array<Eigen::Vector3d, 2> normals;
  /// The grasped face: its centre and its outward normal (towards the robot).
  Eigen::Vector3d face = Eigen::Vector3d::Zero();
  Eigen::Vector3d face_normal = Eigen::Vector3d::Zero();
};
/// Where the hands hold the box of `sequence`: contact_inset from the grasped face along its
/// two neighbouring faces, the robot's contact height above the floor.
HandContacts handContacts(const PivotingSequence& sequence, const MotionSettings& settings,
                          const RobotProfile& robot);

/// The whole-body motion's settings a run may change, declared once (docs/planner.md,
/// "Whole-body motion settings"): the scene's `motion` section, `pivot motion --NAME`, the
/// GUI's motion settings. What is the robot's is in its profile, not here.
std::span<const Setting<MotionSettings>> motionSettingsTable();

/// The defaults with the table's settings the scene's `motion` section writes. Throws
/// InputError "scene.json: motion.dt: must be in [0.001, 0.1] s, got 0".
MotionSettings sceneMotionSettings(const Scene& scene);

/// Turns a solved plan into HRP-2's whole-body motion: each transfer's pivots with steps after
/// the box as it advances, the box set down and released at each regrasp, the transit walked,
/// the box grasped again; the CoM from ZMP preview control and every frame from the
/// prioritized IK. The result is checked (MotionCheck) and refused if any check fails.
/// `model` must have a profile (RobotProfile: the standing posture, the links' roles).
/// Told now and then how much of the work is done (0 to 1); returning false stops it.
using MotionProgress = std::function<bool(double done)>;
MotionResult generateMotion(const Scene& scene, const Plan& plan, const RobotModel& model,
                            const CollisionWorld& world, const MotionSettings& settings = {},
                            const MotionProgress& progress = {});

}  // namespace pivot
