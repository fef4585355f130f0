#pragma once

#include <string>

#include "plan/Plan.h"

namespace pivot {

/// The plan as CSV text, one row per sample: its segment (index, transfer or transit, the grasp
/// held or the grasps walked between), the box's and the robot's poses and, on transfers, the
/// supporting edge's frame (empty cells on transits). docs/formats.md has the columns.
std::string planCsv(const Plan& plan);

}  // namespace pivot
