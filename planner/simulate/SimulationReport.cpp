#include "simulate/SimulationReport.h"

#include <cmath>
#include <cstdio>

namespace pivot {

namespace {

/// Rounded to a micro-unit: the report stays short and its numbers read back the same.
double r6(double x) {
  return std::round(x * 1e6) / 1e6;
}

}  // namespace

Json simulationReportJson(const SimulationResult& result, const PhysicsSettings& settings,
                          const std::string& sceneFile, const std::string& motionFile) {
  Json doc = Json::object();
  doc["format"] = "pivot-simulation/1";
  doc["scene"] = sceneFile;
  doc["motion"] = motionFile;
  doc["engine"] = "MuJoCo " + mujocoVersion();
  doc["ok"] = result.ok;
  doc["failure"] = result.failure.empty()
                       ? Json(nullptr)
                       : Json{{"t", r6(result.failure_t)}, {"cause", result.failure}};
  doc["settings"] = {{"box_mass_kg", settings.box_mass_kg},
                     {"box_friction", settings.box_friction},
                     {"foot_friction", settings.foot_friction},
                     {"foot_torsional_friction", settings.foot_torsional_friction},
                     {"timestep_s", settings.timestep_s},
                     {"leg_kp", settings.leg_kp},
                     {"leg_kd", settings.leg_kd},
                     {"kp", settings.kp},
                     {"kd", settings.kd},
                     {"armature", settings.armature},
                     {"grasp_stiffness", settings.grasp_stiffness},
                     {"grasp_damping", settings.grasp_damping},
                     {"grasp_max_force_n", settings.grasp_max_force_n},
                     {"grasp_rotational_stiffness", settings.grasp_rotational_stiffness},
                     {"grasp_rotational_damping", settings.grasp_rotational_damping},
                     {"grasp_max_torque_nm", settings.grasp_max_torque_nm},
                     {"grasp_release_s", settings.grasp_release_s},
                     {"closed_loop", settings.closed_loop},
                     {"max_step_correction_m", settings.max_step_correction_m},
                     {"max_step_correction_rad", settings.max_step_correction_rad},
                     {"stabilize", settings.stabilize},
                     {"foot_damping", settings.balance.foot_damping},
                     {"foot_return_s", settings.balance.return_s},
                     {"dcm_gain", settings.balance.dcm_gain},
                     {"max_sole_turn_rad", settings.balance.max_turn_rad},
                     {"max_tilt_deg", settings.max_tilt_deg},
                     {"max_base_drop_m", settings.max_base_drop_m},
                     {"goal_position_tol_m", settings.goal_position_tol_m},
                     {"goal_angle_tol_deg", settings.goal_angle_tol_deg},
                     {"box_lost_m", settings.box_lost_m}};
  doc["left_out"] = result.left_out;
  doc["figures"] = {{"duration_s", r6(result.duration_s)},
                    {"simulated_s", r6(result.simulated_s)},
                    {"max_tilt_deg", r6(result.max_tilt_deg)},
                    {"max_base_drop_m", r6(result.max_base_drop_m)},
                    {"max_box_position_error_m", r6(result.max_box_position_error_m)},
                    {"max_box_angle_error_deg", r6(result.max_box_angle_error_deg)},
                    {"final_box_position_error_m", r6(result.final_box_position_error_m)},
                    {"final_box_angle_error_deg", r6(result.final_box_angle_error_deg)},
                    {"max_foot_slip_m", r6(result.max_foot_slip_m)},
                    {"max_foot_tilt_deg", r6(result.max_foot_tilt_deg)},
                    {"max_vertex_slip_m", r6(result.max_vertex_slip_m)},
                    {"max_stance_drift_m", r6(result.max_stance_drift_m)},
                    {"max_stance_turn_deg", r6(result.max_stance_turn_deg)},
                    {"min_zmp_margin_m", r6(result.min_zmp_margin_m)},
                    {"zmp_outside_fraction", r6(result.zmp_outside_fraction)},
                    {"max_hand_force_n", r6(result.max_hand_force_n)},
                    {"max_hand_torque_nm", r6(result.max_hand_torque_nm)},
                    {"hand_saturated_fraction", r6(result.hand_saturated_fraction)},
                    {"max_torque_ratio", r6(result.max_torque_ratio)},
                    {"max_torque_joint", result.max_torque_joint},
                    {"torque_saturated_fraction", r6(result.torque_saturated_fraction)},
                    {"other_contact_frames", result.other_contact_frames}};
  doc["timing"] = {{"wall_time_s", r6(result.wall_time_s)},
                   {"real_time_factor",
                    r6(result.wall_time_s > 0 ? result.simulated_s / result.wall_time_s : 0.0)}};

  Json columns = Json::object();
  auto column = [&](const char* name, auto get) {
    Json values = Json::array();
    for (const SimulationSample& s : result.samples) values.push_back(get(s));
    columns[name] = std::move(values);
  };
  column("t", [](const SimulationSample& s) { return r6(s.t); });
  column("base_height_m", [](const SimulationSample& s) { return r6(s.base_height_m); });
  column("planned_base_height_m",
         [](const SimulationSample& s) { return r6(s.planned_base_height_m); });
  column("tilt_deg", [](const SimulationSample& s) { return r6(s.tilt_deg); });
  column("box_position_error_m",
         [](const SimulationSample& s) { return r6(s.box_position_error_m); });
  column("box_angle_error_deg",
         [](const SimulationSample& s) { return r6(s.box_angle_error_deg); });
  column("zmp_x",
         [](const SimulationSample& s) { return s.has_zmp ? Json(r6(s.zmp.x())) : Json(nullptr); });
  column("zmp_y",
         [](const SimulationSample& s) { return s.has_zmp ? Json(r6(s.zmp.y())) : Json(nullptr); });
  column("zmp_margin_m", [](const SimulationSample& s) {
    return s.has_zmp ? Json(r6(s.zmp_margin_m)) : Json(nullptr);
  });
  column("sole_force_n", [](const SimulationSample& s) { return r6(s.sole_force_n); });
  column("left_hand_force_n", [](const SimulationSample& s) { return r6(s.hand_force_n[0]); });
  column("right_hand_force_n", [](const SimulationSample& s) { return r6(s.hand_force_n[1]); });
  column("left_hand_torque_nm", [](const SimulationSample& s) { return r6(s.hand_torque_nm[0]); });
  column("right_hand_torque_nm", [](const SimulationSample& s) { return r6(s.hand_torque_nm[1]); });
  column("torque_ratio", [](const SimulationSample& s) { return r6(s.torque_ratio); });
  column("left_foot_slip_m", [](const SimulationSample& s) { return r6(s.foot_slip_m[0]); });
  column("right_foot_slip_m", [](const SimulationSample& s) { return r6(s.foot_slip_m[1]); });
  column("left_foot_tilt_deg", [](const SimulationSample& s) { return r6(s.foot_tilt_deg[0]); });
  column("right_foot_tilt_deg", [](const SimulationSample& s) { return r6(s.foot_tilt_deg[1]); });
  column("vertex_slip_m", [](const SimulationSample& s) { return r6(s.vertex_slip_m); });
  doc["samples"] = std::move(columns);
  return doc;
}

std::string simulationLine(const SimulationResult& r) {
  char buf[640];
  const double factor = r.wall_time_s > 0 ? r.simulated_s / r.wall_time_s : 0.0;
  std::snprintf(
      buf, sizeof buf,
      "%s%s%.1f of %.1f s simulated; tilt at most %.1f deg; box %.1f cm and %.1f deg "
      "from its plan at the end (at most %.1f cm, %.1f deg); feet slip %.1f cm and tip "
      "%.1f deg; stance off its plan by at most %.1f cm and %.1f deg; pivot "
      "vertex slips %.1f cm; ZMP outside the soles %.1f %% of the time; hands at most "
      "%.0f N; joints at most %.0f %% of their effort limit (%s); %.1fx real time",
      r.ok ? "upright, box at its goal: " : "FAILED: ", r.ok ? "" : (r.failure + "; ").c_str(),
      r.simulated_s, r.duration_s, r.max_tilt_deg, r.final_box_position_error_m * 100,
      r.final_box_angle_error_deg, r.max_box_position_error_m * 100, r.max_box_angle_error_deg,
      r.max_foot_slip_m * 100, r.max_foot_tilt_deg, r.max_stance_drift_m * 100,
      r.max_stance_turn_deg, r.max_vertex_slip_m * 100, r.zmp_outside_fraction * 100,
      r.max_hand_force_n, r.max_torque_ratio * 100, r.max_torque_joint.c_str(), factor);
  return buf;
}

}  // namespace pivot
