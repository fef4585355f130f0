#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "motion/FootstepPlanner.h"
#include "motion/Motion.h"
#include "robot/RobotModel.h"

namespace pivot {

/// A step as the motion's frames show it: the foot leaves the floor at lift_s (the first frame
/// it does not support) and is back at land_s (the first frame it supports again).
struct MotionFootstep {
  Foot foot = Foot::Left;
  double lift_s = 0.0;
  double land_s = 0.0;
  Pose2 from, to;
};

/// What a motion's frames say about contact with the floor, from the robot model's forward
/// kinematics: where each sole stands, the steps, and the support polygon under the ZMP.
struct MotionContacts {
  std::vector<Stance> soles;                           ///< per frame
  std::vector<MotionFootstep> footsteps;               ///< in time order
  std::vector<std::vector<Eigen::Vector2d>> polygons;  ///< per frame, counter-clockwise
  std::vector<double> zmp_margins;                     ///< per frame: > 0 inside the polygon
};

/// Throws InputError when `model` does not fit `motion` (other joints, a sole link missing) or a
/// frame has the wrong number of joint values. `sole` gives the sole rectangle of the polygons.
MotionContacts motionContacts(const RobotModel& model, const Motion& motion,
                              const FootstepSettings& sole = {});

/// The motion's tables as CSV text (docs/formats.md has the columns): one row per frame (time,
/// phase, support, grasp, base pose, every joint by name, box pose, CoM, ZMP and its margin,
/// both soles), one per step, one per support polygon vertex, one per motion event.
std::string motionFramesCsv(const Motion& motion, const MotionContacts& contacts);
std::string footstepsCsv(const MotionContacts& contacts);
std::string supportPolygonsCsv(const Motion& motion, const MotionContacts& contacts);
std::string motionEventsCsv(const Motion& motion);

/// `text` as one CSV field: quoted, with quotes doubled, when it holds a comma, a quote or a
/// line break.
std::string csvField(const std::string& text);

}  // namespace pivot
