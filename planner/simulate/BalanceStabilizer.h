#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace pivot {

/// The gains of BalanceStabilizer (PhysicsSettings holds them; docs/simulation.md gives why).
struct BalanceGains {
  /// Foot damping, N m s / rad: each standing sole turns at (measured - desired moment) / D.
  double foot_damping = 1000.0;
  /// The soles' turns return to the plan with this time constant, s.
  double return_s = 0.5;
  /// The desired ZMP leads the planned one by this times the measured DCM's lead on the plan's;
  /// above 1 the DCM's error decays (at (gain - 1) times the pendulum's rate), at 1 it is held.
  double dcm_gain = 1.2;
  /// The most each sole turns about each horizontal axis, rad.
  double max_turn_rad = 0.15;
  /// The desired ZMP stays this far inside the support polygon, m: the floor cannot push
  /// outside it.
  double zmp_margin_m = 0.01;
};

/// What the stabilizer reads at one control tick: the floor's push on the soles (what a robot's
/// foot force sensors give), the CoM and its velocity (what its state estimator gives), and the
/// plan's at the same instant, all on the floor plane, in the world.
struct BalanceReading {
  double weight = 0.0;                            ///< the robot's, N
  double force = 0.0;                             ///< vertical, on both soles, N
  std::array<double, 2> foot_force{0.0, 0.0};     ///< left, right, N
  std::array<double, 2> sole_yaw{0.0, 0.0};       ///< each sole's heading, rad
  std::array<bool, 2> touching{false, false};     ///< the sole touches the floor
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();  ///< centre of pressure of the soles
  Eigen::Vector2d com = Eigen::Vector2d::Zero(), com_velocity = Eigen::Vector2d::Zero();
  Eigen::Vector2d planned_zmp = Eigen::Vector2d::Zero();
  Eigen::Vector2d planned_com = Eigen::Vector2d::Zero();
  Eigen::Vector2d planned_com_velocity = Eigen::Vector2d::Zero();
  double com_height = 0.8;  ///< the plan's CoM above the floor, m
  /// The convex hull of the soles that touch the floor (counter-clockwise); empty: unbounded.
  std::vector<Eigen::Vector2d> support;
};

/// Balance on top of a position-controlled walking and pivoting motion: foot damping control of
/// the ankles with DCM feedback (Kajita et al., "Biped walking stabilization based on linear
/// inverted pendulum tracking", IROS 2010, in outline). The desired ZMP is the plan's, moved by
/// the DCM's error, p_d = p_plan + k (xi - xi_plan), xi = c + c' / w, w = sqrt(g / z_c), and
/// drawn back inside the support polygon when it falls outside. Each
/// standing sole then turns about its horizontal axes at its share of the moment error of the
/// floor's push about p_d, divided by the damping, and back towards flat with the return time:
/// the ankles yield where the push is off its place, so the soles stay flat on the floor instead
/// of the stiff robot rocking on their edges, and the push moves where the DCM needs it.
class BalanceStabilizer {
 public:
  explicit BalanceStabilizer(const BalanceGains& gains) : gains_(gains) {}

  /// Advances the soles' turns by dt from a reading.
  void update(const BalanceReading& reading, double dt);

  /// Each sole's turn (left, right) about its own x (roll) and y (pitch) axes, rad: added to its
  /// planned orientation, a positive pitch lowers its toe.
  const std::array<Eigen::Vector2d, 2>& soleTurns() const { return turns_; }
  /// The ZMP the last update aimed for.
  const Eigen::Vector2d& desiredZmp() const { return desired_; }

 private:
  BalanceGains gains_;
  std::array<Eigen::Vector2d, 2> turns_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  Eigen::Vector2d desired_ = Eigen::Vector2d::Zero();
};

}  // namespace pivot
