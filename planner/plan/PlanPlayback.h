#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "plan/Plan.h"

namespace pivot {

/// Nominal speeds that give a plan a clock for playback, until the whole-body motion gives real
/// times: pivoting is slow, walking alone faster. A sample step takes the longer of its
/// distance over the linear speed and its turn over the angular speed.
struct PlaybackSpeeds {
  double transfer_linear = 0.10;   ///< m/s of the box's centre while held
  double transfer_angular = 0.20;  ///< rad/s of the box while held
  double transit_linear = 0.25;    ///< m/s of the robot walking alone
  double transit_angular = 0.50;   ///< rad/s of the robot walking alone
};

/// Where everything is at one playback time.
struct PlanState {
  int segment = -1;        ///< index into plan.segments; -1 for a plan without samples
  std::size_t sample = 0;  ///< the sample at or before the time, within the segment
  double time = 0.0;       ///< the time asked for, clamped to [0, duration]
  Pose2 object;            ///< the box's centre (flat)
  Pose2 robot;
  std::optional<Pose2> edge;  ///< during a transfer: the supporting edge frame
  bool holding = false;       ///< during a transfer
};

/// The clock of a plan: the time at which each sample of each segment is reached.
class PlanPlayback {
 public:
  explicit PlanPlayback(const Plan& plan, PlaybackSpeeds speeds = {});

  double duration() const { return duration_; }
  /// The time the segment starts.
  double segmentStart(int segment) const { return starts_[static_cast<std::size_t>(segment)]; }
  /// The state at time t, interpolating between the two samples around it.
  PlanState at(double t) const;

 private:
  const Plan* plan_;
  std::vector<double> starts_;              ///< per segment
  std::vector<std::vector<double>> times_;  ///< per segment, per sample
  double duration_ = 0.0;
};

}  // namespace pivot
