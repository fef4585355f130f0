#pragma once

#include <span>

#include "scene/Scene.h"
#include "settings/SettingsTable.h"
#include "simulate/BalanceStabilizer.h"

namespace pivot {

/// What the physics replay assumes about the world and the robot's servos, and the tolerances
/// it judges the result by. docs/simulation.md gives the reasons for each default.
struct PhysicsSettings {
  // The box and the floor.
  double box_mass_kg = 10.0;
  /// Coulomb friction between the box and the floor (and the obstacles).
  double box_friction = 0.6;
  /// Coulomb friction between the robot's soles and the floor.
  double foot_friction = 1.0;
  /// Torsional friction of the soles, m: the moment about the normal a sole resists per newton
  /// pressing it (a patch about 0.05 m across, not a point).
  double foot_torsional_friction = 0.05;

  // Integration.
  double timestep_s = 0.001;

  // Joint servos: torque = kp (q_ref - q) + kd (qdot_ref - qdot), clamped to the URDF effort.
  double leg_kp = 20000.0;  ///< N m / rad, the joints between the root and the soles
  double leg_kd = 100.0;    ///< N m s / rad
  double kp = 5000.0;       ///< every other joint
  double kd = 50.0;
  /// Reflected rotor inertia of each joint's motor and gear, kg m^2.
  double armature = 0.1;

  // The grasp model: while the motion says the hands hold the box, a spring-damper joins each
  // hand's contact point to its point on the box when the grasp began, and the hand's
  // orientation to the one the plan gives it on the box at that frame, with equal and opposite
  // forces and torques on both, bounded in magnitude (a grip that slips beyond them).
  double grasp_stiffness = 5000.0;            ///< N / m
  double grasp_damping = 100.0;               ///< N s / m
  double grasp_max_force_n = 250.0;           ///< per hand
  double grasp_rotational_stiffness = 500.0;  ///< N m / rad
  double grasp_rotational_damping = 5.0;      ///< N m s / rad
  double grasp_max_torque_nm = 10.0;          ///< per hand
  /// When the motion lets go, the hold weakens to nothing over this time, s: a hand opens, and
  /// a loaded spring let go at once would kick robot and box.
  double grasp_release_s = 0.3;

  // Feedback on top of the motion's joint trajectories (docs/simulation.md, "Closing the
  // loop"): the plan is carried along with the soles as they really stand on the floor, and
  // each step lands its foot back towards where the plan has it. Off: the joints track the
  // motion as it is (open loop), and the robot drifts with every slip of its feet.
  bool closed_loop = true;
  /// Each step puts its foot back towards where the plan has it by up to this much of the
  /// stance's drift over the floor (m, rad): the robot's feet slip and turn a little with
  /// every pivot, and open loop the whole plan drifts with them.
  double max_step_correction_m = 0.03;
  double max_step_correction_rad = 0.05;
  /// Closed loop: the balance stabilizer (foot damping with DCM feedback) on top of the stance
  /// feedback. Off, the stiff robot rocks on its soles' edges and falls walking.
  bool stabilize = true;
  BalanceGains balance;

  // Tolerances of the verdict.
  /// The root link tilts at most this far from upright, degrees.
  double max_tilt_deg = 30.0;
  /// The root link stays at most this far below its planned height, m.
  double max_base_drop_m = 0.2;
  /// The box ends this close to its planned goal pose, m and degrees.
  double goal_position_tol_m = 0.05;
  double goal_angle_tol_deg = 5.0;
  /// The box is lost (the run stops) when it strays this far from its planned pose, m.
  double box_lost_m = 0.3;
};

/// The physics settings a run may change, declared once (docs/simulation.md, "Settings"): the
/// scene's `physics` section, `pivot simulate --NAME`, the GUI's physics fields.
std::span<const Setting<PhysicsSettings>> physicsSettingsTable();

/// The defaults, with the box's mass and floor friction from the scene (`object.mass`,
/// `object.friction`) and the table's settings its `physics` section writes. Throws InputError
/// "scene.json: physics.kp: must be in [0, 1e+07], got -1".
PhysicsSettings physicsFor(const Scene& scene);

}  // namespace pivot
