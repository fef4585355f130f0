#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "robot/Kinematics.h"
#include "robot/RobotModel.h"

namespace pivot {

/// How the prioritized IK iterates. Position-level tasks take full Newton steps, so a few
/// iterations warm-started from the previous frame converge; the soft tasks take a fraction of
/// their error per iteration, so they pull smoothly instead of snapping.
struct WholeBodyIkSettings {
  /// Iterations of all the tasks per solve.
  int max_iterations = 2;
  /// Then at most this many iterations of the feet and the CoM alone, until they are exact.
  int polish_iterations = 6;
  /// Feet and CoM errors under this end a solve, m (and rad for the feet's orientation).
  double tolerance = 1e-10;
  /// Damping of the feet and CoM levels: tiny, as they must be exact and are well conditioned.
  double damping_exact = 1e-6;
  /// Damping of the hands' positions: keeps the arms finite near their reach.
  double damping_hands = 1e-3;
  /// Damping of the orientation level (waist and palms).
  double damping_soft = 1e-2;
  /// Fraction of the waist's and palms' orientation error corrected per iteration.
  double orientation_gain = 0.5;
  /// A palm's normal within this angle of its target counts as aligned, rad: HRP-2's shoulder
  /// roll barely turns the arm inwards, so an exact alignment would take the chest's yaw.
  double palm_cone = 0.35;
  /// Fraction of a clearance's shortfall corrected per iteration.
  double clearance_gain = 0.5;
  /// Fraction of the posture error corrected per iteration.
  double posture_gain = 0.05;
  /// Joints stay this far inside their limits, rad.
  double limit_margin = 1e-3;
  /// Largest joint change per iteration, rad: a step from a poor start stays in the linear range.
  double max_step = 0.3;
  /// Joints move at most this fraction of their URDF velocity limit over a solve's dt.
  double velocity_scale = 1.0;
};

/// One link's origin kept on the far side of a plane: its coordinate along `direction` (a unit
/// vector), measured from `origin`, stays at least `minimum`. The plane is fixed in the
/// `reference` link, or in the world when `reference` is -1. A one-sided task: it pushes the
/// link out only where it is closer.
struct LinkClearance {
  int link = -1;
  int reference = -1;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitY();
  double minimum = 0.0;
};

/// What the robot should do in one frame, in priority order: support feet fixed, swing foot on
/// its trajectory, CoM on its trajectory, hands on their points, waist upright, palms facing
/// their normals and links clear of each other, then the posture.
struct WholeBodyTargets {
  /// Sole poses; `support` says which feet stand (priority 1); a foot that is not support but has
  /// a pose swings along it (priority 2).
  std::array<std::optional<Eigen::Isometry3d>, 2> feet;  ///< [0] left, [1] right
  std::array<bool, 2> support{true, true};
  /// Centre of mass (priority 3).
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// Hand contact points in the world (priority 4); none: the hand is free.
  std::array<std::optional<Eigen::Vector3d>, 2> hands;  ///< [0] left, [1] right
  /// Where each palm's normal should point (priority 5), with the hands.
  std::array<std::optional<Eigen::Vector3d>, 2> palm_normals;
  /// Links kept clear of other links or of planes in the world (priority 5, shared with the
  /// orientations: a least-squares compromise where they conflict): the elbows off the chest,
  /// the wrists and knees off the box.
  std::vector<LinkClearance> clearances;
  /// The waist upright with this heading (priority 5).
  double waist_yaw = 0.0;
  /// The posture (priority 6); empty: the one the solver was made with.
  Eigen::VectorXd posture;
};

/// How close one solve came.
struct WholeBodyIkReport {
  int iterations = 0;                          ///< of all the tasks
  int polish_iterations = 0;                   ///< of the feet and the CoM alone
  double feet_error = 0.0;                     ///< largest foot error, m or rad
  double com_error = 0.0;                      ///< m
  std::array<double, 2> hand_error{0.0, 0.0};  ///< m, 0 for a free hand
  int saturated_joints = 0;                    ///< joints held at a limit in the last iteration
};

/// Generalized (prioritized) inverse kinematics of a humanoid on a floating base: each task is
/// solved by damped least squares in the null space of the tasks above it; joints that would
/// leave their limits (or move faster than their velocity limit) are held at them and the rest
/// re-solved. One solver per thread; it reuses its storage from one solve to the next.
class WholeBodyIk {
 public:
  /// `model` needs a profile, whose soles and hands the IK places (InputError if not), and
  /// must outlive the solver; `halfSitting` is the default posture. `locked` joints
  /// (q indices) never move.
  WholeBodyIk(const RobotModel& model, const Eigen::VectorXd& halfSitting,
              std::vector<int> locked = {}, const WholeBodyIkSettings& settings = {});

  /// The settings it was made with.
  const WholeBodyIkSettings& settings() const { return settings_; }
  /// How much the posture task pulls each joint back (q order, default 1). Joints that the
  /// tasks above determine (a humanoid's legs: feet, CoM and waist fix them) should get 0, or
  /// the posture's pull on them leaks into the others through the CoM.
  void setPostureWeights(const Eigen::VectorXd& weights);
  /// The metric of every level's least-squares step: moving joint j by d costs costs[j] d^2
  /// (default 1; the base's 6 coordinates cost 1). A costly joint moves only where the others
  /// cannot do the task.
  void setJointCosts(const Eigen::VectorXd& costs);
  /// The robot it solves for.
  const RobotModel& model() const { return model_; }

  /// Moves `base` and `q` towards `targets`, starting from them (the previous frame's
  /// solution): `maxIterations` iterations of every task (0: the settings' max_iterations), then
  /// the feet and the CoM alone until exact. With `dt` > 0 each joint also moves at most its
  /// velocity limit times dt (a frame's worth of motion).
  WholeBodyIkReport solve(const WholeBodyTargets& targets, Eigen::Isometry3d& base,
                          Eigen::VectorXd& q, int maxIterations = 0, double dt = 0.0);

  /// Link poses of the last solve's result (valid after solve()).
  const std::vector<Eigen::Isometry3d>& linkPoses() const { return poses_; }
  /// Indices of the frames used: [left sole, right sole, left hand, right hand].
  const std::array<int, 4>& frameLinks() const { return frames_; }
  /// The palm's normal in hand `hand`'s frame (0 left, 1 right), from the robot's profile.
  const Eigen::Vector3d& palmNormalInHand(int hand) const {
    return palmNormals_[static_cast<std::size_t>(hand)];
  }

 private:
  // Adds one priority level: rows `jacobian` with desired change `error`.
  void addLevel(const Eigen::Ref<const Eigen::MatrixXd>& jacobian,
                const Eigen::Ref<const Eigen::VectorXd>& error, double damping);
  // One step of every task, or of the feet and the CoM only.
  void iterate(const WholeBodyTargets& targets, Eigen::Isometry3d& base, Eigen::VectorXd& q,
               bool exactOnly, WholeBodyIkReport& report);
  // Largest foot and CoM error at poses_ (sets feetError_ and comError_).
  double exactErrors(const WholeBodyTargets& targets);

  const RobotModel& model_;
  Eigen::VectorXd halfSitting_;
  WholeBodyIkSettings settings_;
  std::array<int, 4> frames_{};
  std::array<Eigen::Vector3d, 2> palmNormals_;
  std::vector<bool> lockedMask_;
  Eigen::VectorXd lower_, upper_;
  Eigen::VectorXd postureWeights_;
  Eigen::VectorXd columnScale_;  // W^-1/2 of the joint costs, base columns 1
  Eigen::VectorXd speed_;        // velocity limits, rad/s
  Eigen::VectorXd low_, high_;   // the current solve's bounds

  // Scratch, reused.
  std::vector<Eigen::Isometry3d> poses_;
  FrameJacobian frameJ_;
  ComJacobian comJ_;
  Eigen::MatrixXd rows_;
  Eigen::VectorXd errors_;
  Eigen::MatrixXd projector_;
  Eigen::VectorXd dq_;
  Eigen::MatrixXd reduced_, scaled_;
  Eigen::VectorXd wish_;
  Eigen::VectorXd exactStep_, heldStep_;
  std::array<Eigen::VectorXd, 3> softSteps_;  // hands, orientations and clearances, posture
  std::vector<bool> held_;
  double feetError_ = 0.0, comError_ = 0.0;
};

}  // namespace pivot
