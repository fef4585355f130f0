#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motion/Motion.h"
#include "robot/RobotModel.h"
#include "scene/Scene.h"
#include "simulate/PhysicsSettings.h"

namespace pivot {

/// What the physics shows at one frame of the motion.
struct SimulationSample {
  double t = 0.0;
  /// The root link's height and its tilt from upright.
  double base_height_m = 0.0;
  double planned_base_height_m = 0.0;
  double tilt_deg = 0.0;
  /// The box against its planned pose.
  double box_position_error_m = 0.0;
  double box_angle_error_deg = 0.0;
  /// The ZMP of the soles' contact forces with the floor (the centre of pressure) and its signed
  /// distance inside the polygon of the soles that touch the floor; no value when no sole does.
  bool has_zmp = false;
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
  double zmp_margin_m = 0.0;
  /// Vertical force of the floor on the soles, N.
  double sole_force_n = 0.0;
  /// The force each hand's grasp spring asks for (left, right), N; the applied force is this
  /// bounded by PhysicsSettings::grasp_max_force_n.
  double hand_force_n[2] = {0.0, 0.0};
  /// The torque each hand's grasp asks for, N m (bounded by grasp_max_torque_nm).
  double hand_torque_nm[2] = {0.0, 0.0};
  /// The largest |torque asked| / effort limit over the joints.
  double torque_ratio = 0.0;
  /// How far each planned support sole is tipped from flat (left, right): a sole that rolls
  /// onto an edge shows the robot tipping over, degrees.
  double foot_tilt_deg[2] = {0.0, 0.0};
  /// Horizontal drift of each planned support sole since it was put down (left, right), m.
  double foot_slip_m[2] = {0.0, 0.0};
  /// Horizontal drift of the box's pivot vertex on the floor since the pivot began, beyond
  /// what the plan moves it, m; 0 outside pivots.
  double vertex_slip_m = 0.0;
};

/// The verdict and figures of a physics replay.
struct SimulationResult {
  bool ok = false;
  /// The first failure: time and cause ("t = 12.34 s: fell: the waist tilts 31.2 deg");
  /// empty when ok.
  std::string failure;
  double failure_t = -1.0;
  /// The progress callback stopped the replay (the failure says when).
  bool stopped = false;

  double duration_s = 0.0;   ///< the motion's
  double simulated_s = 0.0;  ///< how far the replay ran (to the end or to the failure)
  double wall_time_s = 0.0;
  /// Obstacles the physics model left out, with why.
  std::vector<std::string> left_out;

  // Figures over the replay.
  double max_tilt_deg = 0.0;
  double max_base_drop_m = 0.0;
  double max_box_position_error_m = 0.0;
  double max_box_angle_error_deg = 0.0;
  double final_box_position_error_m = 0.0;
  double final_box_angle_error_deg = 0.0;
  double max_foot_slip_m = 0.0;
  double max_foot_tilt_deg = 0.0;
  double max_vertex_slip_m = 0.0;
  /// How far the soles that stand are from where the plan puts them, over the floor: the
  /// robot's drift from its plan, m and degrees.
  double max_stance_drift_m = 0.0;
  double max_stance_turn_deg = 0.0;
  double min_zmp_margin_m = 0.0;
  /// Fraction of the frames with a ZMP whose ZMP is outside the support polygon.
  double zmp_outside_fraction = 0.0;
  double max_hand_force_n = 0.0;
  double max_hand_torque_nm = 0.0;
  /// Fraction of the grasped frames in which a hand asked for more than a bound.
  double hand_saturated_fraction = 0.0;
  double max_torque_ratio = 0.0;
  std::string max_torque_joint;
  /// Fraction of the frames in which some joint asked for more than its effort limit.
  double torque_saturated_fraction = 0.0;
  /// Frames in which a robot link other than the soles touched the floor or an obstacle.
  int other_contact_frames = 0;

  std::vector<SimulationSample> samples;  ///< one per motion frame replayed
  /// The robot and the box as simulated, in the input motion's format (frames up to the end of
  /// the replay; the ZMP is the measured one, the support the soles touching the floor).
  Motion simulated;
};

/// Replays `motion` in MuJoCo: the robot starts in the motion's first frame (the box in its
/// planned pose), its joints track the frames through the servos (with the settings' feedback
/// on top when closed_loop), and nothing else moves it: no welds, no external forces, no
/// setting of the base or the box. The hands act on the box
/// through the grasp model only while the frames say they hold it. Stops at the end, at a fall,
/// when the box is lost, or when the physics diverges. `progress`, if given, receives the
/// fraction replayed now and then (every second of motion); returning false stops the replay
/// there (`stopped`). Throws InputError when the model does not fit the motion or MuJoCo
/// refuses the model.
SimulationResult simulateMotion(const RobotModel& model, const Scene& scene, const Motion& motion,
                                const PhysicsSettings& settings,
                                const std::function<bool(double)>& progress = {});

/// MuJoCo's version, "2.2.2".
std::string mujocoVersion();

/// Where MuJoCo's warnings and errors go instead of its log file (MUJOCO_LOG.TXT in the working
/// folder) and stdout. MuJoCo cannot go on after an error: `error` must not return.
void setMujocoMessageHandlers(void (*warning)(const char*), void (*error)(const char*));

}  // namespace pivot
