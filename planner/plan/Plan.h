#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/Pose2.h"
#include "scene/JsonReader.h"

namespace pivot {

/// The state at one sample of a plan.
struct PlanSample {
  Pose2 object;
  Pose2 robot;
  std::optional<Pose2> edge;  ///< transfers only: the supporting edge's frame
};

/// A transfer (robot holding the box with one grasp) or a transit (robot walking alone from one
/// grasp to another while the box stands still).
struct PlanSegment {
  enum class Type { Transfer, Transit };
  Type type = Type::Transfer;
  int grasp = 0;       ///< transfer
  int from_grasp = 0;  ///< transit
  int to_grasp = 0;    ///< transit
  std::vector<PlanSample> samples;
};

enum class PlanStatus { Solved, Failed, Timeout };

const char* statusName(PlanStatus status);

/// A pivot-plan/1 document.
struct Plan {
  std::string scene;
  PlanStatus status = PlanStatus::Failed;
  std::string message;  ///< why, when not solved
  std::uint64_t seed = 1;
  double planning_time_s = 0.0;
  double turning_radius = 0.5;
  Json stats = Json::object();
  std::vector<PlanSegment> segments;

  int regrasps() const;
};

/// A plan's length, Pivot's one "length" of a plan: how far the box's centre travels while it
/// is carried (the box path) plus how far the robot walks alone (the walks), m, summed between
/// samples. `pivot plan`, `pivot validate`, `pivot bench`, the stats and the GUI all give it.
struct PlanLengths {
  double box_m = 0.0;
  double walk_m = 0.0;
  double total() const { return box_m + walk_m; }
};
PlanLengths planLengths(const Plan& plan);

}  // namespace pivot
