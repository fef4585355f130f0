#pragma once

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace pivot {

/// Which feet carry the robot in a frame.
enum class Support { Double, Left, Right };
/// What the robot is doing in a frame.
enum class MotionPhase { Pivot, Step, Release, Walk, Grasp };
/// Things that begin at an instant of a motion.
enum class MotionEventType { Pivot, Step, Release, Grasp };

/// "double", "left", "right".
const char* supportName(Support support);
/// "pivot", "step", "release", "walk", "grasp".
const char* motionPhaseName(MotionPhase phase);
/// "pivot", "step", "release", "grasp".
const char* motionEventName(MotionEventType type);

/// The robot and the box at one instant of a motion.
struct MotionFrame {
  double t = 0.0;
  /// The root link's pose in the world.
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  /// Joint positions in the order of Motion::joint_names.
  Eigen::VectorXd q;
  /// The box's centre pose, tilt included.
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
  /// The robot's centre of mass.
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// The cart-table ZMP of the frames' centre of mass (see docs/formats.md).
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
  Support support = Support::Double;
  /// Both hands hold the box.
  bool grasp = false;
  MotionPhase phase = MotionPhase::Walk;
};

/// Something that begins at time t: a pivot, a step, a release or a grasp.
struct MotionEvent {
  double t = 0.0;
  MotionEventType type = MotionEventType::Step;
  std::string detail;
};

/// Figures of a whole motion.
struct MotionSummary {
  double duration_s = 0.0;
  int pivots = 0;
  int steps = 0;
  /// Largest distance of a hand from its contact point on the box while grasped, m.
  double max_hand_error_m = 0.0;
  /// Smallest distance of the cart-table ZMP inside the support polygon, m.
  double min_zmp_margin_m = 0.0;
  /// Frames times joints outside their limits.
  int joint_limit_violations = 0;
  /// Frames in which a link's collision shape touches an obstacle, the box (beyond the hands)
  /// or another link (MotionCheck's LinkContacts).
  int link_obstacle_contact_frames = 0;
  int link_box_contact_frames = 0;
  int self_contact_frames = 0;
  double generation_time_s = 0.0;
};

/// The names of the robot's frames a viewer needs: soles and hands.
struct MotionLinks {
  std::string left_sole = "left_sole";
  std::string right_sole = "right_sole";
  std::string left_hand = "left_hand";
  std::string right_hand = "right_hand";
};

/// A pivot-motion/1 document: the whole-body motion of the robot and the box's motion, sampled
/// every dt.
struct Motion {
  std::string robot = "assets/hrp2/hrp2.urdf";
  /// The robot's profile as the scene named it (robot.profile); empty: the one beside the URDF.
  std::string profile;
  double dt = 0.01;
  /// The box's mass the frames' ZMP accounts for (the hands' forces on it); 0: the ZMP is the
  /// cart-table one of the CoM alone.
  double box_mass_kg = 0.0;
  MotionLinks links;
  std::vector<std::string> joint_names;
  std::vector<MotionFrame> frames;
  std::vector<MotionEvent> events;
  MotionSummary summary;
};

/// The frame at time t (the nearest by the frames' own times, which a file need not space by
/// dt; the later one on a tie; clamped to the motion); the motion must have frames.
inline const MotionFrame& frameAt(const Motion& motion, double t) {
  const std::vector<MotionFrame>& f = motion.frames;
  const auto next = std::lower_bound(f.begin(), f.end(), t,
                                     [](const MotionFrame& m, double time) { return m.t < time; });
  if (next == f.end()) return f.back();
  if (next != f.begin() && t - std::prev(next)->t < next->t - t) return *std::prev(next);
  return *next;
}

}  // namespace pivot
