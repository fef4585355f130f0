#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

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
};

/// The profile file of a URDF: beside it, its name with `.profile.json` for `.urdf`.
std::filesystem::path profileFileFor(const std::filesystem::path& urdf);

/// Reads a profile for `model`. Throws InputError "file: field: what" for a malformed file or a
/// name the model does not have.
RobotProfile loadRobotProfile(const std::filesystem::path& file, const RobotModel& model);

}  // namespace pivot
