#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/Pose2.h"

namespace pivot {

/// Step limits and timing. The defaults are within what HRP-2 walks (steps of 0.2-0.3 m in about
/// 0.8 s) and suit its 0.24 x 0.138 m soles.
struct FootstepSettings {
  /// Lateral distance between the sole centres when standing, m (HRP-2's hip width).
  double step_width = 0.19;
  /// Largest advance of the landing foot ahead of the stance foot, m.
  double max_forward = 0.25;
  /// Largest step backwards (behind the stance foot), m: shorter, as the robot cannot see there.
  double max_backward = 0.15;
  /// Largest extra lateral distance beyond step_width for side steps, m.
  double max_outward = 0.10;
  /// Smallest lateral distance between the sole centres, m.
  double min_width = 0.16;
  /// Largest yaw of the landing foot relative to the stance foot, rad.
  double max_turn = 0.3;
  /// Soles must stay this far apart (corner to the other sole's side), so the feet never cross.
  double sole_gap = 0.01;
  /// The sole rectangle, m (the URDF's: 0.24 x 0.138).
  double sole_length = 0.24;
  double sole_width = 0.138;
  /// Time on one foot while the other swings, s.
  double single_support_s = 0.6;
  /// Time on both feet while the ZMP moves from one foot to the other, s.
  double double_support_s = 0.2;
  /// Time for the ZMP to move back between the feet after the last step of a series, s.
  double settle_s = 0.4;
  /// On one foot the reference ZMP stands this far from the sole's centre towards the other
  /// foot, m: the pelvis then sways so little from side to side that the shoulders (0.60 m
  /// across) stay inside a 0.62 m walking footprint, and the ZMP stays 0.019 m inside the
  /// 0.138 m sole.
  double zmp_inward = 0.05;
  /// Highest lift of the swing foot, m.
  double swing_height = 0.04;
};

/// Which foot.
enum class Foot { Left = 0, Right = 1 };

/// The poses of both sole centres on the floor.
struct Stance {
  Pose2 left, right;

  /// The pose of foot `f`.
  const Pose2& foot(Foot f) const { return f == Foot::Left ? left : right; }
  /// The pose of foot `f`, to change.
  Pose2& foot(Foot f) { return f == Foot::Left ? left : right; }
};

/// One foot moving from one place on the floor to another while the other foot supports.
struct Footstep {
  Foot foot = Foot::Right;
  Pose2 from, to;
};

/// Steps that bring the feet somewhere, or why not.
struct FootstepPlan {
  bool ok = false;
  std::string message;
  std::vector<Footstep> steps;
  Stance end;  ///< the feet after the last step
};

/// "left" or "right".
const char* footName(Foot foot);
/// The other foot.
inline Foot otherFoot(Foot f) {
  return f == Foot::Left ? Foot::Right : Foot::Left;
}

/// The feet of a robot standing at `robot` (the soles step_width apart, centred on it).
Stance stanceAt(const Pose2& robot, const FootstepSettings& settings);
/// Where foot `f` stands for a robot at `robot`.
Pose2 footAt(const Pose2& robot, Foot f, const FootstepSettings& settings);
/// The robot pose the feet define: the midpoint of the soles, heading their mean yaw.
Pose2 stanceCenter(const Stance& stance);

/// Whether `swing` may land at `landing` while the other foot stands at `stance`: within the
/// step limits, on its own side, and its sole clear of the other by sole_gap (never crossing).
/// `why`, if given, receives the broken limit.
bool stepAllowed(const Pose2& stance, Foot swing, const Pose2& landing,
                 const FootstepSettings& settings, std::string* why = nullptr);

/// Steps that follow a robot path (poses on the floor, a few cm apart, the first one near where
/// the feet are): each step lands the swing foot where it stands for the farthest path pose it
/// can reach within the limits, alternating feet, until both stand for the last pose. It walks
/// forwards, sideways, backwards or turns as the path goes. Feet already there take no step.
FootstepPlan stepsAlong(const Stance& start, const std::vector<Pose2>& path,
                        const FootstepSettings& settings);
/// Steps from `start` to the stance for `target`, along the straight interpolation of the robot
/// pose between them.
FootstepPlan stepsTo(const Stance& start, const Pose2& target, const FootstepSettings& settings);

/// The swing foot's sole pose at fraction u in [0, 1] of single support: it rises to
/// swing_height and lands flat, with zero velocity at both ends.
Eigen::Isometry3d swingFootPose(const Footstep& step, double u, const FootstepSettings& settings);
/// A foot standing flat on the floor at `pose`.
Eigen::Isometry3d solePose(const Pose2& pose);
/// Where a frame stands on the floor: its position and heading (the inverse of solePose).
Pose2 floorPose(const Eigen::Isometry3d& t);
/// The minimum-jerk time law 10u^3 - 15u^4 + 6u^5 on [0, 1] (clamped): no speed or acceleration
/// at either end.
double smoothStep(double u);

/// The convex hull (counter-clockwise) of the soles in contact.
std::vector<Eigen::Vector2d> supportPolygon(const Stance& stance, bool left, bool right,
                                            const FootstepSettings& settings);
/// Signed distance of `p` from the boundary of the convex polygon: > 0 inside.
double polygonMargin(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

}  // namespace pivot
