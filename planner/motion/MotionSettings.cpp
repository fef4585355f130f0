#include <array>

#include "motion/MotionGenerator.h"

namespace pivot {

namespace {

using S = MotionSettings;
using Entry = Setting<MotionSettings>;
using Field = double& (*)(S&);

const std::array kSettings{
    Entry{"dt", "s", "frame period of the motion", 0.001, 0.1,
          Field{[](S& s) -> double& { return s.dt; }}},
    Entry{"pivot_time", "s", "time of a pivot of the largest angle; smaller ones take less", 0.05,
          10, Field{[](S& s) -> double& { return s.pivot_time_s; }}},
    Entry{"min_pivot_time", "s", "time of the smallest pivot", 0.01, 10,
          Field{[](S& s) -> double& { return s.min_pivot_time_s; }}},
    Entry{"tilt_time", "s", "time to tilt the box onto its supporting edge, and to set it down",
          0.05, 10, Field{[](S& s) -> double& { return s.tilt_time_s; }}},
    Entry{"hands_time", "s", "time for the hands to reach the box from rest, or to leave it", 0.1,
          10, Field{[](S& s) -> double& { return s.hands_time_s; }}},
    Entry{"rest_time", "s", "standing time before the first action and after the last", 0, 60,
          Field{[](S& s) -> double& { return s.rest_time_s; }}},
    Entry{"hold_offset", "m",
          "while holding, the feet stand this far ahead of the plan's robot pose", -0.3, 0.3,
          Field{[](S& s) -> double& { return s.hold_offset; }}},
    Entry{"step_trigger", "m", "during a transfer the robot steps once its stance is this far off",
          0.005, 1, Field{[](S& s) -> double& { return s.step_trigger_m; }}},
    Entry{"step_trigger_turn", "rad", "or turned this far from where it should be", 0.005, 1,
          Field{[](S& s) -> double& { return s.step_trigger_rad; }}},
    Entry{"contact_inset", "m", "the hands hold the side faces this far from the grasped face", 0,
          0.5, Field{[](S& s) -> double& { return s.contact_inset; }}},
    Entry{"hand_clearance", "m",
          "the hands approach and leave the faces along their normals from "
          "this far",
          0, 0.3, Field{[](S& s) -> double& { return s.hand_clearance; }}},
    Entry{"chest_yaw_cost", "", "cost of moving the chest's yaw joint in the IK (others 1)", 0.001,
          1e6, Field{[](S& s) -> double& { return s.chest_yaw_cost; }}},
    Entry{"chest_pitch_cost", "", "cost of moving the chest's pitch joint in the IK", 0.001, 1e6,
          Field{[](S& s) -> double& { return s.chest_pitch_cost; }}},
    Entry{"max_forward", "m", "largest advance of the landing foot ahead of the stance foot", 0.01,
          1, Field{[](S& s) -> double& { return s.footsteps.max_forward; }}},
    Entry{"max_backward", "m", "largest step behind the stance foot", 0.01, 1,
          Field{[](S& s) -> double& { return s.footsteps.max_backward; }}},
    Entry{"max_outward", "m", "largest extra lateral distance beyond the step width", 0, 0.5,
          Field{[](S& s) -> double& { return s.footsteps.max_outward; }}},
    Entry{"min_width", "m", "smallest lateral distance between the sole centres", 0.01, 1,
          Field{[](S& s) -> double& { return s.footsteps.min_width; }}},
    Entry{"max_turn", "rad", "largest yaw of the landing foot relative to the stance foot", 0.01,
          1.5, Field{[](S& s) -> double& { return s.footsteps.max_turn; }}},
    Entry{"single_support", "s", "time on one foot while the other swings", 0.1, 5,
          Field{[](S& s) -> double& { return s.footsteps.single_support_s; }}},
    Entry{"double_support", "s", "time on both feet while the ZMP moves across", 0.01, 5,
          Field{[](S& s) -> double& { return s.footsteps.double_support_s; }}},
    Entry{"settle", "s", "time for the ZMP to come back between the feet after the last step", 0.01,
          5, Field{[](S& s) -> double& { return s.footsteps.settle_s; }}},
    Entry{"zmp_inward", "m", "on one foot the reference ZMP stands this far towards the other", 0,
          0.2, Field{[](S& s) -> double& { return s.footsteps.zmp_inward; }}},
    Entry{"swing_height", "m", "highest lift of the swing foot", 0.005, 0.3,
          Field{[](S& s) -> double& { return s.footsteps.swing_height; }}},
};

}  // namespace

std::span<const Setting<MotionSettings>> motionSettingsTable() {
  return kSettings;
}

MotionSettings sceneMotionSettings(const Scene& scene) {
  MotionSettings s;
  readSceneSettings(motionSettingsTable(), scene, "motion", s);
  return s;
}

}  // namespace pivot
