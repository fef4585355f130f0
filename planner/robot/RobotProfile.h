#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scene/RobotVolumes.h"

namespace pivot {

class RobotModel;

/// What the pipeline needs to know of a humanoid beyond its URDF: which links play which role,
/// which joints stay still or move at a cost, and how it stands. Read from a
/// `pivot-robot-profile/1` file beside the URDF (docs/formats.md). Links are link indices and
/// joints q indices of the model it was read for; pairs are [left, right].
struct RobotProfile {
  std::string name;

  std::array<int, 2> soles{-1, -1};  ///< frames on the soles' centres, on the floor
  std::array<int, 2> hands{-1, -1};  ///< frames on the palms' contact points
  std::array<int, 2> shoulders{-1, -1}, elbows{-1, -1}, wrists{-1, -1}, knees{-1, -1};
  int chest = -1;

  /// Joints the whole-body motion keeps at their standing value.
  std::vector<int> locked;
  /// The chest's yaw and pitch joints; -1 when the robot has none.
  int chest_yaw = -1, chest_pitch = -1;
  /// The legs' joints: those on the chains from the root to the soles (derived, not written).
  std::vector<int> legs;

  /// The standing posture: the root link this high above the soles' plane, the joints at q.
  double waist_height = 0.0;
  Eigen::VectorXd standing;

  /// The planning volumes ("planning"): what a scene's robot takes where the scene writes none.
  RobotSpec volumes;

  /// The sole rectangle, m: written, or taken from the collision box under each sole frame.
  double sole_length = 0.0, sole_width = 0.0;
  /// The lateral distance between the sole frames in the standing posture, m (derived).
  double step_width = 0.0;
  /// The cart-table CoM height while the hands are at the box and while they are free, m.
  double holding_com_height = 0.0, walking_com_height = 0.0;
  /// The hands hold the box this high above the floor, m.
  double contact_height = 0.0;
  /// The left palm's normal in the left hand frame, pointing out of the palm (the right's is
  /// its mirror image across the robot's sagittal plane, y negated).
  Eigen::Vector3d palm_normal = Eigen::Vector3d::Zero();
  /// While the hands are at the box: each elbow's axis this far out from the chest's mid-plane,
  /// each wrist's this far outside the box's side face, each knee's this far out from the
  /// grasped face, m.
  double elbow_clearance = 0.0, wrist_clearance = 0.0, knee_clearance = 0.0;

  /// The palm normal of hand `hand` (0 left, 1 right) in its hand frame.
  Eigen::Vector3d palmNormal(int hand) const {
    return hand == 0 ? palm_normal
                     : Eigen::Vector3d(palm_normal.x(), -palm_normal.y(), palm_normal.z());
  }
};

/// Reads a profile for `model`. Throws InputError "file: field: what" for a malformed file or a
/// name the model does not have.
RobotProfile loadRobotProfile(const std::filesystem::path& file, const RobotModel& model);

}  // namespace pivot
