#include "simulate/PhysicsSettings.h"

#include <array>

namespace pivot {

namespace {

using S = PhysicsSettings;
using Entry = Setting<PhysicsSettings>;
using Field = double& (*)(S&);

const std::array kSettings{
    Entry{"foot_friction", "", "Coulomb friction of the soles on the floor", 0, 5,
          Field{[](S& s) -> double& { return s.foot_friction; }}},
    Entry{"foot_torsion", "m", "torsional friction of the soles: moment per newton pressing", 0, 1,
          Field{[](S& s) -> double& { return s.foot_torsional_friction; }}},
    Entry{"grip", "N", "the most force each hand's hold gives", 0, 1e4,
          Field{[](S& s) -> double& { return s.grasp_max_force_n; }}},
    Entry{"grip_torque", "N m", "the most torque each hand's hold gives", 0, 1e4,
          Field{[](S& s) -> double& { return s.grasp_max_torque_nm; }}},
    Entry{"grasp_stiffness", "N/m", "stiffness of each hand's hold", 0, 1e7,
          Field{[](S& s) -> double& { return s.grasp_stiffness; }}},
    Entry{"grasp_damping", "N s/m", "damping of each hand's hold", 0, 1e6,
          Field{[](S& s) -> double& { return s.grasp_damping; }}},
    Entry{"leg_kp", "N m/rad", "servo stiffness of the leg joints", 0, 1e7,
          Field{[](S& s) -> double& { return s.leg_kp; }}},
    Entry{"leg_kd", "N m s/rad", "servo damping of the leg joints", 0, 1e5,
          Field{[](S& s) -> double& { return s.leg_kd; }}},
    Entry{"kp", "N m/rad", "servo stiffness of the other joints", 0, 1e7,
          Field{[](S& s) -> double& { return s.kp; }}},
    Entry{"kd", "N m s/rad", "servo damping of the other joints", 0, 1e5,
          Field{[](S& s) -> double& { return s.kd; }}},
    Entry{"armature", "kg m^2", "reflected rotor inertia of each joint", 0, 100,
          Field{[](S& s) -> double& { return s.armature; }}},
    Entry{"timestep", "s", "physics step", 1e-5, 0.01,
          Field{[](S& s) -> double& { return s.timestep_s; }}},
    Entry{"foot_damping", "N m s/rad",
          "balance stabilizer: each standing sole turns at its moment error over this", 1, 1e6,
          Field{[](S& s) -> double& { return s.balance.foot_damping; }}},
    Entry{"foot_return", "s",
          "balance stabilizer: time constant of the soles' turns going back to the plan", 0.01, 100,
          Field{[](S& s) -> double& { return s.balance.return_s; }}},
    Entry{"dcm_gain", "",
          "balance stabilizer: the desired ZMP leads the plan's by this times the DCM's error", 0,
          10, Field{[](S& s) -> double& { return s.balance.dcm_gain; }}},
};

}  // namespace

std::span<const Setting<PhysicsSettings>> physicsSettingsTable() {
  return kSettings;
}

PhysicsSettings physicsFor(const Scene& scene) {
  PhysicsSettings s;
  s.box_mass_kg = scene.object_mass;
  s.box_friction = scene.object_friction;
  readSceneSettings(physicsSettingsTable(), scene, "physics", s);
  return s;
}

}  // namespace pivot
